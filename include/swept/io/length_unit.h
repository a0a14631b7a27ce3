// The length unit a file of exact geometry declares for model coordinates.
#pragma once

namespace swept {

/// What one model unit is in a STEP or IGES file: the numbers are written
/// as they are, and the file says they are in this unit.
enum class LengthUnit { Millimetre, Centimetre, Metre, Inch };

/// Millimetres in one `unit`: 1, 10, 1000, 25.4.
[[nodiscard]] double millimetresPer(LengthUnit unit) noexcept;

}  // namespace swept
