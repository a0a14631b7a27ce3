// Meshes of patch sets: Bézier patches (Newell's teapot, a NURBS surface cut
// into its Bézier patches) sampled on a uniform grid each, welded into one
// mesh without cracks, oriented consistently across the patches and outward
// where that is decidable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "swept/math/span.h"
#include "swept/mesh/mesh.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/nurbs_surface.h"

namespace swept {

/// Positions closer than this fraction of the diagonal of the model's
/// bounding box weld into one vertex. Two evaluations of a shared patch edge
/// (in opposite directions, by different nets) differ by rounding, about
/// 1e-15 of the model's size; samples of one patch lie about size / samples
/// apart (closer only right next to a collapsed edge, where they approach
/// the pole at the rate of the patch's derivatives). 1e-7 sits between the
/// two, with room for data whose shared points were written with fewer
/// digits than a double has. It is about the resolution of the float a Mesh
/// stores (3e-8 of a coordinate): a model far from the origin may have
/// vertices that round to one float, the double mesh never.
inline constexpr double kDefaultWeldTolerance = 1e-7;

/// Parameters of meshPatches.
struct PatchMeshParams {
    /// Samples per patch along u (N >= 2) and along v (M >= 2): the patch is
    /// evaluated at u_i = i/(N-1), v_j = j/(M-1).
    std::uint32_t samplesU = 9;
    std::uint32_t samplesV = 9;
    /// Relative weld tolerance (kDefaultWeldTolerance); values below 1e-14,
    /// the rounding of an evaluation, are taken as 1e-14.
    double weldTolerance = kDefaultWeldTolerance;
    /// Normals of the patches meeting at one vertex that are less than this
    /// angle (radians) apart are averaged into one normal (a smooth join);
    /// farther apart they stay separate (a crease: one position, two
    /// normals). 10°: a smooth join of patches given with a few digits is
    /// off by a fraction of a degree, a crease meant as one is off by more.
    double smoothAngle = 0.17453292519943295;
    /// Turn patches so that each connected set runs one way, and each set
    /// outward where decidable (see meshPatches); false keeps every patch's
    /// own orientation (S_u × S_v).
    bool orient = true;
    /// Texture coordinates: each patch's own (u, v) in [0, 1]².
    bool uvs = true;
};

/// A mesh of patches and what was done to make it.
template <class Real>
struct PatchMesh {
    BasicMesh<Real> mesh;
    /// Per patch: whether its winding and normals were turned around (its
    /// orientation is that of -S_u × S_v in the mesh).
    std::vector<std::uint8_t> turned;
    /// Per patch: its connected set (patches joined through welded edges,
    /// each shared by exactly two triangles of two patches; patches that
    /// only touch at a vertex stay apart), numbered from 0 in the order of
    /// their lowest patch.
    std::vector<std::uint32_t> component;
    std::size_t components = 0;
    /// Per connected set: whether its outward side was decided (by its
    /// signed volume) or left as its first patch runs (flat or balanced).
    std::vector<std::uint8_t> outwardDecided;
    /// Welded edges shared by two patches that still run the same way after
    /// the turns: 0 for any orientable set (a Möbius band gives more).
    std::size_t orientationConflicts = 0;
    /// The weld distance used, in model units.
    double weldDistance = 0.0;
};

/// Samples every patch on its N × M grid (positions by eval, normals by
/// normalAt, which takes the limit at a collapsed edge) and joins them:
///
/// - Welding: samples within weldDistance = weldTolerance × (diagonal of the
///   bounding box of all samples) of an earlier vertex become that vertex
///   (the lowest-numbered one within reach), found through a spatial hash
///   of cells of that size, in the order of the patches and of their
///   samples (row by row), so the result depends on nothing but the input.
///   Shared edges weld into one row of vertices, a collapsed edge into one
///   vertex, and triangles with a repeated vertex are dropped.
/// - Triangles: quad (i, j) of a patch gives (P_ij, P_i+1,j, P_i+1,j+1)
///   and (P_ij, P_i+1,j+1, P_i,j+1), counter-clockwise seen from S_u × S_v.
/// - Orientation (params.orient): patches sharing a welded edge must run
///   that edge opposite ways. Each connected set is walked from its lowest
///   patch, which keeps its orientation, turning the others as the
///   majority of the shared edges between two patches asks. Then the set's
///   outward side: its signed volume about the centroid of its vertices,
///   (1/6) sum (a-c)·((b-c)×(d-c)), is made positive. For a closed set that
///   is the enclosed volume, whatever c; for an open one it is (1/3) of the
///   area-weighted mean of (p - c)·n, normals pointing away from the set's
///   centre on the whole (outward for a cup, a dome or a tube). When that
///   volume is within 1e-9 of the set's diagonal cubed (a flat or balanced
///   set) the set keeps the orientation of its lowest patch
///   (outwardDecided false). Turning a patch reverses its triangles and
///   negates its normals, so winding and normals always agree.
/// - Normals: at each vertex, the normals of the samples that welded into
///   it are grouped, each joining the first group whose first normal is
///   within smoothAngle, and each group's normal is their normalised mean;
///   a crease keeps several. The mesh then has normalIndices (and
///   uvIndices when params.uvs: uvs holds every sample's (u, v)).
///
/// The result says nothing about closure: checkMesh tells (the Utah
/// teapot has boundary edges, a NURBS sphere none).
///
/// nullopt when a patch is invalid (validate), samplesU or samplesV < 2,
/// weldTolerance or smoothAngle is NaN,
/// the samples are more than 2^32 - 1, or a sample or the diagonal of their
/// bounding box is not finite.
template <class Real>
[[nodiscard]] std::optional<PatchMesh<Real>> meshPatches(Span<const BezierPatch> patches,
                                                         const PatchMeshParams& params = {});

/// meshPatches of the surface's Bézier patches (decomposeToBezierPatches):
/// N × M samples per knot span pair, so the grid follows the knots. nullopt
/// also when the surface is invalid.
template <class Real>
[[nodiscard]] std::optional<PatchMesh<Real>> meshSurface(const NurbsSurface& surface,
                                                         const PatchMeshParams& params = {});

/// The patch with u reversed, S'(u, v) = S(1 - u, v): the same surface with
/// its rows in the opposite order and the opposite orientation.
[[nodiscard]] BezierPatch reversedU(const BezierPatch& patch);

}  // namespace swept
