// Meshes of patch sets: Bézier patches (Newell's teapot, a NURBS surface cut
// into its Bézier patches) sampled on a uniform grid each, welded into one
// mesh without cracks, oriented consistently across the patches and outward
// where that is decidable.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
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
    /// evaluated at u_i = i/(N-1), v_j = j/(M-1). With a tolerance, the
    /// fewest samples each way (2 lets the tolerance alone decide).
    std::uint32_t samplesU = 9;
    std::uint32_t samplesV = 9;
    /// An absolute distance tolerance in model units (> 0), or none: a
    /// uniform N × M grid on every patch. With one, each patch gets its own
    /// N × M from the bound of its interpolation error (see meshPatches and
    /// interpolationErrorBound), shared edges the larger of their two
    /// patches' counts, and the mesh lies within the tolerance of the
    /// patches and they within it of the mesh (in double; a float mesh adds
    /// the rounding of its coordinates, which the tolerance also covers).
    std::optional<double> tolerance;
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

namespace detail {
struct PatchMeshWork;
}  // namespace detail

/// The working arrays of meshPatchesInto (per sample: positions, normals,
/// vertex and normal numbers; the spatial hash), kept with a result so that
/// meshing into it again allocates nothing once it was as large. It holds
/// nothing of the result: a copy starts empty, and assigning keeps its own.
class PatchMeshWorkspace {
public:
    PatchMeshWorkspace() noexcept;
    ~PatchMeshWorkspace();
    PatchMeshWorkspace(const PatchMeshWorkspace&) noexcept;
    PatchMeshWorkspace& operator=(const PatchMeshWorkspace&) noexcept;
    PatchMeshWorkspace(PatchMeshWorkspace&&) noexcept;
    PatchMeshWorkspace& operator=(PatchMeshWorkspace&&) noexcept;

    /// The arrays (made on first use).
    detail::PatchMeshWork& work();

private:
    std::unique_ptr<detail::PatchMeshWork> work_;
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
    /// Per triangle of the mesh: the patch it samples.
    std::vector<std::uint32_t> trianglePatch;
    /// Per patch: the samples of its grid along u and v, (N, M) (with a
    /// tolerance its own; its edges may have more, see meshPatches).
    std::vector<std::array<std::uint32_t, 2>> grid;
    /// meshPatchesInto's working arrays, kept for the next call (not part
    /// of the result; a copy of the result gets an empty one).
    PatchMeshWorkspace workspace;
};

/// Bounds on the second partial derivatives of a patch over [0, 1]²:
/// |S_uu| <= uu, |S_uv| <= uv, |S_vv| <= vv (Euclidean norms) everywhere.
struct SecondDerivativeBound {
    double uu = 0.0, uv = 0.0, vv = 0.0;
};

/// The bound, the largest over the k × k cells of [0, 1]² (k = 16) of a
/// bound on each cell, from the cell's own control net (the patch on the
/// cell, by halving the homogeneous net four times each way), in the cell's
/// parameters (s, t), of side 1/k: a derivative of order r is k^r times
/// smaller there than in (u, v).
///
/// The cells are reached through a quadtree (sides 1/4, 1/8, 1/16), and a
/// cell whose three bounds are each at most a value the surface is known to
/// reach is not split: no cell inside it can raise the result. The values
/// known to be reached are |S_uu|, |S_uv|, |S_vv| at the cells' centres
/// and, for a polynomial patch, at the corners of the finest cells; the
/// result is the larger of the finest cells' bounds and those values. It
/// is a bound whatever is set aside (the largest |S_uu| lies in a cell that
/// was split to the end, or in one set aside, where it is at most a value
/// reached), and it is never above the largest bound of all 256 cells.
///
/// Polynomial (Farin §16.5): S_ss = m(m-1) sum Δ^{2,0}P_ij B_{i,m-2} B_{j,n}
/// is a convex combination of the second differences times m(m-1), so
/// |S_ss| <= m(m-1) max |Δ^{2,0}P_ij|, likewise |S_st| <= mn max |Δ^{1,1}P_ij|,
/// |S_tt| <= n(n-1) max |Δ^{0,2}P_ij|, and the third derivatives with
/// m(m-1)(m-2), m(m-1)n, ... and the third differences.
///
/// Rational: translation changes no derivative, so take c, the centre of the
/// box of the cell's P_ij, R = max |P_ij - c| (|S - c| <= R: S is a convex
/// combination of the P_ij), and the homogeneous patch A = w (S - c), the
/// polynomial patch of the net Q_ij = w_ij (P_ij - c), with w = sum w_ij B B
/// >= w_min = min w_ij > 0. By the Leibniz rule on A = w (S - c):
///   A_s   = w_s (S - c) + w S_s
///   A_ss  = w_ss (S - c) + 2 w_s S_s + w S_ss
///   A_st  = w_st (S - c) + w_s S_t + w_t S_s + w S_st
///   A_sss = w_sss (S - c) + 3 w_ss S_s + 3 w_s S_ss + w S_sss
///   A_sst = w_sst (S - c) + w_ss S_t + 2 w_st S_s + 2 w_s S_st + w_t S_ss + w S_sst,
/// each solved for its last term: with a_kl and w_kl the polynomial bounds
/// above for the nets Q and w (a_10 = m max |Δ^{1,0}Q_ij|, w_10 = m max
/// |Δ^{1,0}w_ij|, a_20 = m(m-1) max |Δ^{2,0}Q_ij|, ...),
///   |S_s|   <= D_s = (a_10 + w_10 R) / w_min   (D_t the same in t)
///   |S_ss|  <= E_ss = (a_20 + 2 w_10 D_s + w_20 R) / w_min
///   |S_st|  <= E_st = (a_11 + w_10 D_t + w_01 D_s + w_11 R) / w_min
///   |S_sss| <= (a_30 + 3 w_10 E_ss + 3 w_20 D_s + w_30 R) / w_min
///   |S_sst| <= (a_21 + w_20 D_t + 2 w_11 D_s + 2 w_10 E_st + w_01 E_ss + w_21 R) / w_min
/// and their mirrors in t. (With every w_ij = 1 these are the polynomial
/// bounds.) Each chained step adds what A's own bound already holds, so
/// alone they overestimate by a factor that subdivision does not remove;
/// hence per cell, in (u, v), the smaller of E and the exact second
/// derivative at the cell's centre plus what the third derivatives can add
/// within half a cell, 1/(2k), each way:
///   M_uu(cell) = min(k² E_ss, |S_uu(centre)| + (1/(2k)) k³ (|S_sss| + |S_sst|)),
/// the third-derivative term shrinking with the cell, so the bound tends to
/// the true maximum of |S_uu|. The same for S_uv and S_vv.
[[nodiscard]] SecondDerivativeBound secondDerivativeBound(const BezierPatch& patch);

/// The bound on |S(u, v) - L(u, v)|, between a patch and its piecewise-linear
/// interpolant L on any triangulation of its parameter square whose every
/// triangle spans at most hu = 1/(N-1) in u and hv = 1/(M-1) in v (Filip,
/// Magedson & Markot 1986):
///   (1/8) (hu² M_uu + 2 hu hv M_uv + hv² M_vv).
/// Why: at (u, v) in a triangle with corners x_k and barycentric weights λ_k,
/// Taylor's theorem with the integral remainder at each corner gives
/// L - S = (1/2) sum λ_k r_k, |r_k| <= du_k² M_uu + 2 |du_k dv_k| M_uv + dv_k² M_vv
/// (d = x_k - (u, v)), the linear terms cancelling as sum λ_k d_k = 0;
/// sum λ_k du_k² is the variance of u over the corners, at most hu²/4 for
/// values in an interval of length hu, and by Cauchy-Schwarz
/// sum λ_k |du_k dv_k| <= hu hv / 4. So both triangles of a grid quad, and
/// the stitching triangles of meshPatches (which span no more), obey it.
/// A bound at equal parameters bounds the distance both ways (each point of
/// the patch within it of the mesh and each point of the mesh within it of
/// the patch), but it also counts the acceleration along the surface that a
/// rational parametrisation has (moving no point off the surface), so
/// there the mesh is closer than the bound: 0.4 of it on nurbsSphere, under
/// 0.1 on random rational bicubics (polynomial patches: about 0.6).
[[nodiscard]] double interpolationErrorBound(const SecondDerivativeBound& bound, std::uint32_t N, std::uint32_t M);

/// The (N, M) with N >= minN, M >= minM, N, M >= 2, that brings
/// interpolationErrorBound within `tolerance` with the fewest quads
/// (N-1)(M-1) (then the fewest N + M), or nullopt when the tolerance is
/// not > 0 or the bound not finite, or N or M would exceed 2^31.
[[nodiscard]] std::optional<std::array<std::uint32_t, 2>> samplesForTolerance(const SecondDerivativeBound& bound,
                                                                              double tolerance, std::uint32_t minN,
                                                                              std::uint32_t minM);

/// Samples every patch on its N × M grid (positions and normals as
/// evalGridInto gives them, surface/surface_grid.h: normalAt's limit at a
/// collapsed edge; a stitched patch, below, its core grid and each edge's
/// row the same way) and joins them:
///
/// - Welding: samples within weldDistance = weldTolerance × (diagonal of the
///   bounding box of all samples) of an earlier vertex become that vertex
///   (the lowest-numbered one within reach), in the order of the patches
///   and of their samples (row by row), so the result depends on nothing
///   but the input. Shared edges weld into one row of vertices, a collapsed
///   edge into one vertex, and triangles with a repeated vertex are dropped.
///   One exception: a sample inside a patch (off its sides) is compared
///   with the other samples of its own patch only where they are its
///   neighbours along u or v. Patches meet each other, and themselves (a
///   collapsed edge, a seam), along their sides, while the samples inside
///   a patch lie about size / samples apart; so only a patch that folds
///   back onto itself to within weldDistance is meshed differently (it
///   keeps both layers). How: the samples on the sides of every patch go
///   through a spatial hash; those inside a patch do only where a tile of
///   8 × 8 of them, grown by the weld distance, meets the box of a tile of
///   another patch, or where two neighbouring samples of the patch are
///   within reach (a degenerate parametrisation, where all its samples do);
///   every other sample inside a patch is farther than weldDistance from
///   every sample of the other patches, and a vertex of its own.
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
/// With params.tolerance t (a Bézier patch lies in the convex hull of its
/// net, so all of this is decided before sampling):
/// - Each patch's (N, M) = samplesForTolerance(secondDerivativeBound(patch),
///   t', samplesU, samplesV), t' = t - (weldTolerance × the diagonal of the
///   box of all control points: what welding can move a vertex) - (for a
///   float mesh, 2^-24 of the largest |corner| of that box: what rounding
///   a coordinate can move it); nullopt when t' <= 0 or a count is refused.
/// - Edges: the sides of two patches whose control polygons (and weights,
///   up to one factor) are equal within that weld distance, either way
///   round, found by their welded end points, are one edge, sampled by all
///   of them at the largest count any asks for along it (so at the same
///   points: the same curve at the same parameters). A side whose polygon
///   is one point (a collapsed edge: the teapot's lid and bottom, a
///   sphere's poles) is no edge; its samples weld into its pole, whose
///   normals stay normalAt's limits. A side shared with no other keeps its
///   patch's count.
/// - A patch whose sides all have its own counts is its N × M grid as
///   above. Otherwise (N, M raised to at least 3) its core, samples 1..N-2 ×
///   1..M-2 of the grid, is triangulated as the grid, and each side's
///   samples are joined to the core's outer row by a zipper (each step
///   advances the row whose next sample comes first), the strips meeting on
///   the diagonals from the corners. No triangle spans more than 1/(N-1) in
///   u or 1/(M-1) in v, so the bound holds on every one, and every segment
///   between two samples of a shared side is used by one triangle of each
///   patch: no T-junction.
/// - The result: every point of the patches within t of the mesh and every
///   point of the mesh within t of its patch.
/// - Folds: a triangle across a fold sharper than its patch's samples (the
///   teapot's spout lip at 1e-2 of its size) can face away from its
///   corners' normals, which checkMesh counts as an inverted face. Each
///   patch with such a triangle is then asked for twice its samples each
///   way (2N - 1, 2M - 1: its old samples among them) and the whole is
///   meshed again, up to four times, while the samples stay within twice
///   those of the first mesh. More samples only bring the mesh closer.
/// Shared edges must be whole sides: a side that meets two sides of
/// another patch (a T-shaped layout of the patches themselves) is not
/// matched and may leave a crack of up to twice the tolerance.
///
/// The result says nothing about closure: checkMesh tells (the Utah
/// teapot has boundary edges, a NURBS sphere none).
///
/// nullopt when a patch is invalid (validate), samplesU or samplesV < 2,
/// weldTolerance or smoothAngle is NaN, the tolerance is refused (above),
/// the samples are more than 2^32 - 1, or a sample or the diagonal of their
/// bounding box is not finite.
template <class Real>
[[nodiscard]] std::optional<PatchMesh<Real>> meshPatches(Span<const BezierPatch> patches,
                                                         const PatchMeshParams& params = {});

/// meshPatches into an existing result, reusing the capacity of its arrays
/// and of its workspace (no allocation and no page faults when it was as
/// large before): for meshing again and again, as an editor does while a
/// control point is dragged. The same result as meshPatches; false, and
/// `out` emptied, where meshPatches gives nullopt.
template <class Real>
bool meshPatchesInto(Span<const BezierPatch> patches, const PatchMeshParams& params, PatchMesh<Real>& out);

/// meshPatches of the surface's Bézier patches (decomposeToBezierPatches):
/// N × M samples per knot span pair, so the grid follows the knots (with a
/// tolerance, each span pair its own, its neighbours sharing its edges by
/// construction). nullopt also when the surface is invalid.
///
/// Without a tolerance, with N, M >= 3 and no interior knot of multiplicity
/// of the degree or more (the surface is C1 across its knot lines), the
/// same mesh (vertices, normals, triangles and uvs, numbered in the same
/// order) comes straight from the surface's own sample grid: a grid point
/// is one vertex of every patch it lies in by construction, and only the
/// points on the grid's border (seams, poles) go through the welder. So
/// the surface is not compared with itself inside: one that touches itself
/// away from its border is not welded there. Positions and normals are the
/// surface's on the grid (evalGridInto), which differ from its patches' by
/// rounding, and where patches meet the normal is the surface's rather than
/// the mean of the patches' (the same, to rounding, on a C1 surface). Where
/// two neighbouring samples are within the weld distance, or along a seam
/// the patches run the same way (a Möbius band), meshPatches decides. An
/// open surface is sampled, and its triangles and uvs written, a strip of
/// knot spans at a time on every thread (math/parallel.h), each at its
/// place: the mesh is the same, bit for bit, whatever the thread count.
template <class Real>
[[nodiscard]] std::optional<PatchMesh<Real>> meshSurface(const NurbsSurface& surface,
                                                         const PatchMeshParams& params = {});

/// meshSurface into an existing result, as meshPatchesInto.
template <class Real>
bool meshSurfaceInto(const NurbsSurface& surface, const PatchMeshParams& params, PatchMesh<Real>& out);

/// The patch with u reversed, S'(u, v) = S(1 - u, v): the same surface with
/// its rows in the opposite order and the opposite orientation.
[[nodiscard]] BezierPatch reversedU(const BezierPatch& patch);

}  // namespace swept
