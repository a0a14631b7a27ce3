// What the viewer draws for its state: the scene's draw list with the
// state's layers and selection, and the de Casteljau construction. No GL.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "swept/view/draw_list.h"
#include "swept/view/scene_draw.h"
#include "swept/view/viewer_state.h"

namespace swept {

/// The draw options of a state: its layers, hidden objects and selection.
[[nodiscard]] DrawOptions drawOptionsOf(const ViewerState& state);

/// Appends the de Casteljau construction of the cubic `cp` at t: the
/// segments and points of every level (level 0, the control polygon, first),
/// each level in its own colour, and the point B(t) on the curve, larger,
/// all on top of the surfaces.
void appendDeCasteljau(DrawList& list, const BezierPiece& piece, double t, std::size_t object = kNoObject);

/// A curvature comb of `chain` (do Carmo §1-5): at `perPiece` + 1 equally
/// spaced parameters of each piece a tooth from C(u) along -N, the side
/// away from the centre of curvature, of length κ(u) · scale, with κ and N
/// from the exact C' and C'' (curve/differential.h); then the strip joining
/// the teeth's ends. scale makes the longest tooth `maxLength`. Nothing
/// for a straight chain.
void appendCurvatureComb(DrawList& list, const BezierChain& chain, double maxLength, std::size_t perPiece = 16,
                         std::size_t object = kNoObject);

/// Tangent vectors of `chain`: at `perPiece` + 1 equally spaced parameters of
/// each piece a segment from C(u) to C(u) + length · T(u), T = C'/|C'| (none
/// where C' = 0).
void appendTangents(DrawList& list, const BezierChain& chain, double length, std::size_t perPiece = 4,
                    std::size_t object = kNoObject);

/// A text drawn on the canvas beside a point of the scene.
struct CanvasLabel {
    Point3 at{0.0};
    std::string text;
};

/// In de Casteljau mode with a curve selected: "P0" ... "Pn" at its control
/// points (where they are shown: a Hermite tangent at its handle), and at
/// the construction's point on the curve "piece K, t = T" (T with two
/// decimals). Empty otherwise.
[[nodiscard]] std::vector<CanvasLabel> canvasLabels(const SwpModel& model, const ViewerState& state);

/// The 2D canvas's grid: the lines x = k step and y = k step of the plane
/// z = 0 (the multiples a Ctrl drag snaps to) over `box` and a quarter of its
/// size around it, every fifth line in the major colour. Nothing for a step
/// that would need more than 400 lines across.
void appendCanvasGrid(DrawList& list, const Box3& box, double step, const DrawPalette& palette = {});

/// The viewer's picture of `model` (the displayed model, see displayModel):
/// buildSceneDraw with drawOptionsOf(state), plus, in de Casteljau mode with
/// a curve selected, the construction of its selected piece at state.t;
/// in the 2D canvas the grid of appendCanvasGrid at state.snapStep instead
/// of the ground grid; the curvature combs and the tangents of the visible
/// curves when display asks, each sized from its curve's own extent (the
/// diagonal of the box of its points): the longest tooth a fifth of it, the
/// tangents a tenth.
[[nodiscard]] SceneDraw viewerSceneDraw(const SwpModel& model, const ViewerState& state);

}  // namespace swept
