#include "swept/math/edit_distance.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace swept {

std::size_t editDistance(std::string_view a, std::string_view b) {
    // d[i][j]: the distance of a's first i letters and b's first j, kept as
    // three rows (a swap looks two rows back).
    const std::size_t n = b.size();
    std::vector<std::size_t> twoBack(n + 1), back(n + 1), row(n + 1);
    for (std::size_t j = 0; j <= n; ++j) back[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= n; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            row[j] = std::min({back[j] + 1, row[j - 1] + 1, back[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                row[j] = std::min(row[j], twoBack[j - 2] + 1);
        }
        std::swap(twoBack, back);
        std::swap(back, row);
    }
    return back[n];
}

}  // namespace swept
