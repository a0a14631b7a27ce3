#include "suggest.h"

#include <algorithm>
#include <utility>

namespace swept::cli {

std::size_t editDistance(const std::string& a, const std::string& b) {
    // d[i][j]: the distance of a's first i letters and b's first j, kept as
    // three rows (Damerau's swap looks two rows back).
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

std::vector<std::string> closeMatches(const std::string& typed, const std::vector<std::string>& names) {
    const std::size_t allowed = typed.size() >= 5 ? 2 : 1;
    std::vector<std::pair<std::size_t, std::string>> found;
    for (const std::string& name : names) {
        const std::size_t d = editDistance(typed, name);
        const bool prefix = !typed.empty() && name.compare(0, typed.size(), typed) == 0;
        if (prefix || (d <= allowed && d * 3 <= std::max(typed.size(), name.size()))) found.emplace_back(d, name);
    }
    std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::string> out;
    for (auto& f : found) out.push_back(std::move(f.second));
    return out;
}

std::string quotedAlternatives(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (k > 0) s += k + 1 == names.size() ? " or " : ", ";
        s += "'" + names[k] + "'";
    }
    return s;
}

}  // namespace swept::cli
