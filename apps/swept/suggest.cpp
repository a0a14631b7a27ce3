#include "suggest.h"

#include <algorithm>
#include <utility>

#include "swept/math/edit_distance.h"

namespace swept::cli {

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
