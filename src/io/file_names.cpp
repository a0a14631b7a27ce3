#include "swept/io/file_names.h"

namespace swept {

namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";

bool keptAsItIs(unsigned char c, bool first) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_') return true;
    return (c == '.' || c == '-') && !first;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
    std::uint64_t h = 14695981039346656037ull;
    for (char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    return h;
}

std::string escapeFileName(std::string_view name) {
    std::string out;
    out.reserve(name.size());
    for (std::size_t i = 0; i < name.size(); ++i) {
        const auto c = static_cast<unsigned char>(name[i]);
        if (keptAsItIs(c, i == 0)) {
            out += static_cast<char>(c);
        } else {
            out += '%';
            out += kHexDigits[c >> 4];
            out += kHexDigits[c & 0xF];
        }
    }
    return out;
}

std::string fileNameFor(std::string_view name, std::string_view before, std::string_view after) {
    const std::string escaped = escapeFileName(name);
    const std::size_t fixed = before.size() + after.size();
    if (fixed + escaped.size() <= kMaxFileNameBytes) return std::string(before) + escaped + std::string(after);
    // "~" and 16 hex digits of the hash after as much of the escaped name as fits.
    constexpr std::size_t kHashText = 17;
    if (fixed + kHashText > kMaxFileNameBytes) return {};
    std::size_t keep = kMaxFileNameBytes - fixed - kHashText;
    // Back off to the start of a %XX escape that the cut would split.
    for (std::size_t k = 1; k <= 2 && k <= keep; ++k)
        if (escaped[keep - k] == '%') {
            keep -= k;
            break;
        }
    std::string out(before);
    out.append(escaped, 0, keep);
    out += '~';
    const std::uint64_t h = fnv1a64(name);
    for (int shift = 60; shift >= 0; shift -= 4) out += kHexDigits[(h >> shift) & 0xF];
    out += after;
    return out;
}

std::string_view extensionOf(std::string_view path) noexcept {
    const std::size_t slash = path.find_last_of('/');
    const std::string_view file = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = file.find_last_of('.');
    if (dot == std::string_view::npos || dot == 0) return {};
    return file.substr(dot + 1);
}

bool sameIgnoringCase(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    for (std::size_t k = 0; k < a.size(); ++k)
        if (lower(a[k]) != lower(b[k])) return false;
    return true;
}

}  // namespace swept
