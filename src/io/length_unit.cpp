#include "swept/io/length_unit.h"

namespace swept {

double millimetresPer(LengthUnit unit) noexcept {
    switch (unit) {
        case LengthUnit::Millimetre:
            return 1.0;
        case LengthUnit::Centimetre:
            return 10.0;
        case LengthUnit::Metre:
            return 1000.0;
        case LengthUnit::Inch:
            return 25.4;
    }
    return 1.0;
}

}  // namespace swept
