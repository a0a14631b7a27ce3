// What the viewer draws for its state: the scene's draw list with the
// state's layers and selection, and the de Casteljau construction. No GL.
#pragma once

#include <array>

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

/// The viewer's picture of `model` (the displayed model, see displayModel):
/// buildSceneDraw with drawOptionsOf(state), plus, in de Casteljau mode with
/// a curve selected, the construction of its selected piece at state.t.
[[nodiscard]] SceneDraw viewerSceneDraw(const SwpModel& model, const ViewerState& state);

}  // namespace swept
