// A closed interval of the real line: a curve's parameter domain, a piece's
// parameter range.
#pragma once

namespace swept {

/// Parameter interval [lo, hi].
struct Interval {
    double lo = 0.0;
    double hi = 0.0;
};

}  // namespace swept
