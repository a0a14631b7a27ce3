// The front door of the library: every public header of swept_core (math,
// curves, sampling, frames, surfaces, meshes), for programs that link
// swept::core and would rather not pick headers one by one. It uses the
// standard library and glm only: no files, no streams, no OpenGL. The SWP
// parser, building and the file writers are in swept/io.h (swept::io).
// docs/library.md says which header answers which question.
#pragma once

#include "swept/math/binomial.h"
#include "swept/math/box.h"
#include "swept/math/convex_hull.h"
#include "swept/math/edit_distance.h"
#include "swept/math/interval.h"
#include "swept/math/jet.h"
#include "swept/math/number_range.h"
#include "swept/math/number_text.h"
#include "swept/math/roots.h"
#include "swept/math/saturating.h"
#include "swept/math/span.h"
#include "swept/math/turn.h"
#include "swept/math/vec.h"

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier.h"
#include "swept/curve/bezier_chain.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/bezier_piece.h"
#include "swept/curve/bspline.h"
#include "swept/curve/catmull_rom.h"
#include "swept/curve/chain_analysis.h"
#include "swept/curve/circle.h"
#include "swept/curve/circle_nurbs.h"
#include "swept/curve/continuity.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/curve.h"
#include "swept/curve/differential.h"
#include "swept/curve/easing.h"
#include "swept/curve/hermite.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/natural_spline.h"
#include "swept/curve/nearest.h"
#include "swept/curve/nurbs.h"
#include "swept/curve/piecewise_cubic.h"

#include "swept/sampling/chain_sampling.h"
#include "swept/sampling/curve_sample.h"
#include "swept/sampling/flatten.h"
#include "swept/sampling/uniform_sampling.h"

#include "swept/frame/course_frames.h"
#include "swept/frame/frame.h"
#include "swept/frame/frenet.h"
#include "swept/frame/rotation_minimizing.h"

#include "swept/surface/bezier_patch.h"
#include "swept/surface/cap.h"
#include "swept/surface/nurbs_revolution.h"
#include "swept/surface/nurbs_surface.h"
#include "swept/surface/patch_mesh.h"
#include "swept/surface/revolve.h"
#include "swept/surface/surface.h"
#include "swept/surface/surface_differential.h"
#include "swept/surface/surface_error.h"
#include "swept/surface/sweep.h"

#include "swept/mesh/check.h"
#include "swept/mesh/mesh.h"
