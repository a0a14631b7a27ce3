#include "swept/io/printable.h"

#include <cstdint>

namespace swept {

namespace {

void appendHex(std::string& out, unsigned char byte) {
    static const char kDigits[] = "0123456789abcdef";
    out += "\\x";
    out += kDigits[byte >> 4];
    out += kDigits[byte & 0xF];
}

/// The length of the well-formed UTF-8 sequence at s[i] (2..4) and its code
/// point, or 0 when the bytes there are not one (RFC 3629: no overlong
/// forms, no surrogates, nothing past U+10FFFF).
std::size_t utf8Sequence(std::string_view s, std::size_t i, std::uint32_t& code) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    std::uint32_t min = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2, code = lead & 0x1Fu, min = 0x80;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3, code = lead & 0x0Fu, min = 0x800;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4, code = lead & 0x07u, min = 0x10000;
    } else {
        return 0;
    }
    if (i + length > s.size()) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code = (code << 6) | (byte(i + k) & 0x3Fu);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return length;
}

/// Code points shown escaped although well-formed (see the header).
bool hiddenCodePoint(std::uint32_t c) {
    return (c >= 0x80 && c <= 0x9F) || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0xFFFE ||
           c == 0xFFFF;
}

}  // namespace

std::string printableText(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\\') {
            out += "\\\\";
            ++i;
        } else if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
            ++i;
        } else if (c < 0x80) {
            appendHex(out, c);
            ++i;
        } else {
            std::uint32_t code = 0;
            const std::size_t n = utf8Sequence(text, i, code);
            if (n == 0 || hiddenCodePoint(code)) {
                // One byte at a time: a malformed sequence may hide a good one after its first byte.
                const std::size_t bytes = n == 0 ? 1 : n;
                for (std::size_t k = 0; k < bytes; ++k) appendHex(out, static_cast<unsigned char>(text[i + k]));
                i += bytes;
            } else {
                out.append(text, i, n);
                i += n;
            }
        }
    }
    return out;
}

}  // namespace swept
