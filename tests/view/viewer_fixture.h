// A model file on disk opened as the viewer opens it: the live model and
// the viewer's first state, for the headless viewer tests.
#pragma once

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "swept/scene/swp_parse.h"
#include "swept/view/viewer_state.h"
#include "test_support.h"

namespace swept::test {

struct ViewerFixture {
    std::string path;
    LiveModel live;
    ViewerState state;
};

/// Writes `text` to a fresh m.swp and opens it in an 800x600 window; the
/// model must open, and must parse without errors.
inline ViewerFixture openViewerModel(const char* text) {
    ViewerFixture f;
    f.path = makeTempDir() + "/m.swp";
    std::ofstream(f.path, std::ios::binary) << text;
    std::string error;
    auto live = openLiveModel(f.path, error);
    EXPECT_TRUE(live) << error;
    EXPECT_TRUE(live->errors.empty()) << formatDiagnostic(live->errors[0]);
    f.live = std::move(*live);
    f.state = initialState(f.live.session.model(), {800, 600});
    return f;
}

}  // namespace swept::test
