// `swept view`: the interactive viewer and curve editor. The window is in
// viewer/viewer.cpp, or viewer/viewer_unavailable.cpp in a build without it.
#pragma once

#include <iosfwd>
#include <string>

#include "subcommand.h"

namespace swept::cli {

struct ViewArgs {
    std::string model;              ///< SWP file, edited in place
    std::string script;             ///< input script to replay ("" for none)
    std::string size = "1280x800";  ///< window size, WIDTHxHEIGHT
};

/// Opens the viewer's window (needs a display); kBadInput when there is no
/// display or GL 3.3 context, when a scripted save or screenshot fails, or
/// when the program was built without the viewer.
int runView(const ViewArgs& args, std::ostream& out, std::ostream& err);

}  // namespace swept::cli
