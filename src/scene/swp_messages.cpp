#include "swp_messages.h"

#include <algorithm>
#include <array>

#include "swept/math/edit_distance.h"
#include "swept/math/number_range.h"

namespace swept::swp {

std::optional<std::size_t> editDistance(std::string_view a, std::string_view b) {
    constexpr std::size_t kMaxLength = 32;
    if (a.size() > kMaxLength || b.size() > kMaxLength) return std::nullopt;
    if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > 2) return std::nullopt;
    return swept::editDistance(a, b);
}

std::string printableByte(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string(1, c);
    static const char* hex = "0123456789abcdef";
    return {'\\', 'x', hex[u >> 4], hex[u & 15]};
}

std::string quoted(std::string_view text) {
    constexpr std::size_t kMax = 24;
    std::string s;
    for (char c : text.substr(0, kMax)) s += printableByte(c);
    if (text.size() > kMax) s += "...";
    return "'" + s + "'";
}

std::string count(std::size_t n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string acceptedRange() {
    static_assert(kSmallestMagnitude == 1e-30 && kLargestMagnitude == 1e30, "the text below states the range");
    return "swept takes 0 or a magnitude from 1e-30 to 1e30 (docs/swp-format.md, Numbers swept accepts)";
}

std::string at(SourceLoc loc) { return std::to_string(loc.line) + ":" + std::to_string(loc.column); }

std::optional<std::string_view> closestWord(std::string_view word, const std::vector<std::string_view>& candidates) {
    std::size_t best = 3;
    std::optional<std::string_view> closest;
    for (const std::string_view c : candidates) {
        const auto d = editDistance(word, c);
        if (d && *d < best) best = *d, closest = c;
    }
    return closest;
}

std::string listOf(const std::vector<std::string_view>& items, std::string_view conjunction) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += i + 1 == items.size() ? " " + std::string(conjunction) + " " : ", ";
        out += items[i];
    }
    return out;
}

}  // namespace swept::swp
