// The models shown in docs/swp-format.md are valid: every fenced block
// parses without an error, and every surface in them builds a mesh with
// triangles and without a NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "swept/io.h"
#include "swept/io/model_files.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(DocFormatExamples, EveryModelShownParsesAndBuilds) {
    const std::optional<std::string> doc = readFile(std::string(SWEPT_SOURCE_DIR) + "/docs/swp-format.md");
    ASSERT_TRUE(doc.has_value());
    std::size_t blocks = 0, surfaces = 0, at = 0;
    while ((at = doc->find("```", at)) != std::string::npos) {
        const std::size_t body = doc->find('\n', at) + 1;
        const std::size_t end = doc->find("```", body);
        ASSERT_NE(end, std::string::npos);
        const std::string text = doc->substr(body, end - body);
        at = end + 3;
        ++blocks;
        SCOPED_TRACE(text);
        ParseResult r = parseSwp(text, "swp-format.md");
        ASSERT_TRUE(r.model.has_value()) << (r.errors.empty() ? "" : formatDiagnostic(r.errors.front()));
        EXPECT_TRUE(r.warnings.empty()) << formatDiagnostic(r.warnings.front());
        // The files they name (teapot.bpt, logo.svg) are the examples'.
        const ModelFileMessages files =
            loadModelFileMessages(*r.model, std::string(SWEPT_SOURCE_DIR) + "/examples/swp-format.swp");
        EXPECT_TRUE(files.errors.empty()) << formatDiagnostic(files.errors.front());
        EXPECT_TRUE(files.warnings.empty()) << formatDiagnostic(files.warnings.front());
        for (std::size_t i = 0; i < r.model->objects.size(); ++i) {
            if (!isSurface(r.model->objects[i].kind)) continue;
            const SurfaceMesh<double> s = buildSurface<double>(*r.model, i, BuildOptions{});
            const MeshCheck c = checkMesh(s.mesh);
            EXPECT_GT(c.triangles, 0u);
            EXPECT_EQ(c.nonFinite, 0u);
            ++surfaces;
        }
    }
    EXPECT_GE(blocks, 5u);
    EXPECT_GE(surfaces, 5u);
}

}  // namespace
}  // namespace swept::test
