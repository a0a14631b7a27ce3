// Self-intersections of a triangle mesh: pairs of triangles that meet
// other than along the vertices and edges they share.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swept/math/box.h"
#include "swept/math/vec.h"
#include "swept/mesh/check.h"
#include "swept/mesh/mesh.h"

namespace swept {

/// What findSelfIntersections found.
struct MeshIntersections {
    /// Unordered pairs of triangles that intersect, each counted once.
    std::size_t pairs = 0;
    /// The first pairs (f, g), f < g, in lexicographic order, at most
    /// maxPairsReported of them.
    std::vector<std::array<std::uint32_t, 2>> examples;
    /// The union of the boxes of the intersections (segments, or coplanar
    /// overlaps) of every intersecting pair, in double: where they are.
    /// Empty when there are none. Its corners are rounded: a message's
    /// "where", not a predicate.
    Box3 where;
    /// Triangles that took no part: a corner index out of range, a
    /// non-finite coordinate, or corners that coincide or lie on one line
    /// (exactly). checkMesh reports them; they intersect nothing here.
    std::size_t skipped = 0;

    [[nodiscard]] bool intersects() const noexcept { return pairs > 0; }
};

/// Whether triangles a and b (corners in any order) intersect, the rule of
/// findSelfIntersections, decided exactly (orientation predicates in double
/// with an exact fallback by floating-point expansions, Shewchuk 1997;
/// exact unless products of coordinates overflow or underflow). After the
/// plane-side rejection of Möller (1997), the closed triangles meet exactly
/// when an edge of one meets the other (segment against triangle: the
/// crossing point by three orientations, or in the plane, for coplanar
/// ones, by 2D orientations): a few predicates more than Guigue–Devillers
/// (2003) for the pairs that get that far, with no special cases for
/// corners on edges or planes.
///
/// Both are closed sets, so touching counts: a corner of one on the other,
/// an edge across an edge. What the two share as a mesh does not count:
///   - Corners of a and b at the same coordinates are one vertex (welded or
///     not: an unwelded seam, as in STL, is not an intersection).
///   - One shared vertex v: they intersect when they have a point other
///     than v in common (their intersection is a segment or area of
///     positive size away from v), found as the edge opposite v in one
///     meeting the other triangle.
///   - A shared edge: they intersect only when they are coplanar and lie on
///     the same side of it (folded onto each other, an overlap of positive
///     area); meeting along the edge alone, or at an angle, is not.
///   - All three corners shared (a duplicate face): they intersect.
/// A degenerate triangle (corners that coincide or are collinear) or one
/// with a non-finite coordinate intersects nothing.
[[nodiscard]] bool trianglesIntersect(const std::array<Point3, 3>& a, const std::array<Point3, 3>& b);

/// Whether the triangle has non-finite coordinates or its corners
/// coincide or lie on one line, exactly: one that trianglesIntersect
/// never counts.
[[nodiscard]] bool degenerateTriangle(const std::array<Point3, 3>& t);

/// The pairs of triangles of the mesh that intersect by trianglesIntersect
/// (f < g, each unordered pair once), with up to maxPairsReported of them
/// as examples and the box of where they meet. The triangles' boxes go into
/// a bounding-volume hierarchy (median splits, O(F log F) to build), and
/// each triangle's box is looked up in it: about O(F log F) for a mesh
/// whose triangles each overlap few others. Single-threaded; positions are
/// used in double.
template <class Real>
[[nodiscard]] MeshIntersections findSelfIntersections(const BasicMesh<Real>& mesh, std::size_t maxPairsReported = 16);

/// Adds what `x` found to a verdict, as `swept check` judges it: "it passes
/// through itself: N pairs of triangles intersect, within (x, y, z) to
/// (x, y, z)" (numbers to 6 digits), a failure for a surface meant to be
/// closed (it encloses no volume then), a warning otherwise. Nothing when
/// no pair intersects.
void judgeIntersections(const MeshIntersections& x, bool expectClosed, MeshVerdict& verdict);

}  // namespace swept
