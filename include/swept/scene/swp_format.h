// Writes a model back as SWP text.
#pragma once

#include <string>

#include "swept/scene/swp_model.h"

namespace swept {

/// Canonical SWP text of a model: lowercase keywords, one object per
/// paragraph, one control point per line as [x y] or [x y z], numbers in
/// the shortest form that reads back to the same double, options only where
/// they differ from the defaults. parseSwp(formatSwp(m)) gives m again.
[[nodiscard]] std::string formatSwp(const SwpModel& model);

}  // namespace swept
