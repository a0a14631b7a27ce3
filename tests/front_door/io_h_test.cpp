// swept/io.h alone is enough to read a model and write its meshes: this file
// includes nothing else of swept.
#include "swept/io.h"

#include <gtest/gtest.h>

#include <sstream>

namespace swept {
namespace {

TEST(FrontDoor, IoHeaderAloneParsesBuildsAndWrites) {
    const ParseResult parsed = parseSwp("circ profile 8 0.5\ncirc path 16 2\ngcyl torus profile path\n", "t.swp");
    ASSERT_TRUE(parsed.model);
    const std::optional<std::size_t> torus = parsed.model->find("torus");
    ASSERT_TRUE(torus);
    const SurfaceMesh<float> mesh = buildSurface<float>(*parsed.model, *torus, BuildOptions{});
    EXPECT_EQ(mesh.mesh.vertexCount(), 8u * 16u);
    std::ostringstream obj;
    ObjWriter writer(obj, ObjFlavor::Swept);
    writer.write(mesh.mesh, "torus");
    EXPECT_TRUE(writer.finish());
    EXPECT_EQ(obj.str().rfind("o torus\n", 0), 0u);
    const ParseResult broken = parseSwp("circ profile 8\n", "b.swp");
    EXPECT_FALSE(broken.model);
    ASSERT_FALSE(broken.errors.empty());
    EXPECT_EQ(formatDiagnostic(broken.errors.front()).rfind("b.swp:", 0), 0u);
}

}  // namespace
}  // namespace swept
