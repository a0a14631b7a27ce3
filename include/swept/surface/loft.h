// Lofted (skinned) surfaces: the NURBS surface through an ordered list of
// section curves (Piegl & Tiller, The NURBS Book, 2nd ed., §10.3), made
// compatible by degree elevation and knot merging, then interpolated across
// the sections by global interpolation (curve/interpolate.h).
#pragma once

#include <optional>
#include <vector>

#include "swept/curve/interpolate.h"
#include "swept/curve/nurbs.h"
#include "swept/math/span.h"
#include "swept/surface/nurbs_surface.h"

namespace swept {

/// How to loft.
struct LoftParams {
    /// The degree q across the sections (in v): at least 1 (else nullopt),
    /// and capped at K - 1 for K sections, open or closed.
    int degreeV = 3;
    /// A ring of sections: the surface is periodic in v, C^{q-1} across the
    /// seam between the last section and the first.
    bool closed = false;
    /// The v step between consecutive sections from the mean distance between
    /// their corresponding control points (after they are made compatible).
    Parametrization parametrization = Parametrization::ChordLength;
};

/// A loft and where its sections lie on it.
struct Loft {
    NurbsSurface surface;
    /// v_k for section k: S(u, v_k) = C_k(u') for u' the section's own
    /// parameter mapped linearly to u in [0, 1]. Open: v_0 = 0 < ... <
    /// v_{K-1} = 1, the domain in v. Closed: v_0 = 0 < ... < v_{K-1} < 1, the
    /// seam period 1; the v domain is [0, 1] for odd q and
    /// [(v_{K-1} - 1)/2, (v_{K-1} + 1)/2] for even q (periodicKnots).
    std::vector<double> sectionV;
};

/// The surface through the sections C_0..C_{K-1} (K >= 2):
///
/// 1. Compatible sections: each is clamped to its own domain [a_k, b_k] (by
///    knot insertion), raised to the highest degree p among them
///    (elevateDegree), and reparametrised linearly to [0, 1]; then every
///    section gets, by insertKnot, the interior knots the others have, with
///    the largest multiplicity any has (a knot of multiplicity p + 1, a jump,
///    is completed by repeating the control point there), so all share one
///    knot vector U and m control points. Knots within the knot tolerance
///    (1e-12 of [0, 1]) count as one.
/// 2. v parameters: parametersFromDistances of the mean over i of
///    |P_{i,k} - P_{i,k-1}| (and, closed, of |P_{i,0} - P_{i,K-1}|).
/// 3. Each column i of homogeneous control points (w_ik P_ik, w_ik) is
///    interpolated across the sections at those v_k: interpolateValues on
///    averagedKnots (open) or interpolateClosedValues on periodicKnots
///    (closed), one solve for all columns.
///
/// Layout: u is the sections' (normalised) parameter, degree p on U, m rows;
/// v runs across the sections, degree q; P_ij = points[i countV() + j] with
/// i along the section and j across. Since the homogeneous points are
/// interpolated, S^w(u, v_k) = sum_i N_i(u) P^w_ik = C^w_k(u): the surface
/// passes through every section exactly (up to rounding), rational ones too.
///
/// Weights: when every section is non-rational (all weights 1) the surface is
/// a B-spline surface (no weights). Otherwise the weights are interpolated as
/// the fourth coordinate; where they differ between sections the interpolant
/// of positive weights can dip to 0 or below between sections (interpolation
/// overshoots), and then the result is refused (nullopt) rather than given
/// with a pole; equal weights across sections interpolate to themselves.
///
/// nullopt if there are fewer than 2 sections, a section is not valid
/// (validate), degreeV < 1, the compatible degree exceeds kMaxBSplineDegree,
/// two consecutive sections have the same control points under ChordLength
/// or Centripetal (a zero v step), or a weight of the result is not > 0.
[[nodiscard]] std::optional<Loft> loft(Span<const Nurbs> sections, const LoftParams& params);

/// loft's surface alone.
[[nodiscard]] std::optional<NurbsSurface> loftSections(Span<const Nurbs> sections, const LoftParams& params);

}  // namespace swept
