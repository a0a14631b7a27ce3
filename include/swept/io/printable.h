// Names and paths made safe to print: in messages, OBJ lines, SVG text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace swept {

/// `text` as a message may show it: printable ASCII and well-formed UTF-8
/// pass as they are; every other byte is written as \xNN (two lowercase hex
/// digits): control characters (0x00-0x1F, 0x7F), the bytes of malformed
/// UTF-8 (stray continuation bytes, overlong forms, surrogates, values past
/// U+10FFFF, truncated sequences), and the bytes of the code points that
/// would change how a terminal shows the rest of the line or that XML does
/// not allow: C1 controls (U+0080-U+009F), the bidirectional embeddings,
/// overrides and isolates (U+202A-U+202E, U+2066-U+2069) and the
/// noncharacters U+FFFE, U+FFFF. A backslash becomes \\ so that the
/// result reads back unambiguously. The result never holds a newline, a
/// NUL, or invalid UTF-8.
[[nodiscard]] std::string printableText(std::string_view text);

/// One character of UTF-8 text: its length in bytes and its code point.
struct Utf8Char {
    std::size_t length = 0;
    std::uint32_t code = 0;
};

/// The character of well-formed UTF-8 (RFC 3629) that starts at text[i]
/// (i < text.size()): an ASCII byte is one of length 1; length 0 when the
/// bytes there are not a character (a stray continuation byte, an overlong
/// form, a surrogate, a value past U+10FFFF, a truncated sequence).
[[nodiscard]] Utf8Char utf8CharAt(std::string_view text, std::size_t i) noexcept;

}  // namespace swept
