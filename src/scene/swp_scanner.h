// The scanner of SWP text: tokens the way the course's C++ `>>` reads them,
// and where '#' starts a comment. Private to the parser.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_model.h"

namespace swept::swp {

[[nodiscard]] constexpr bool isBlank(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// A character that can start a number: a digit, a sign or a point.
[[nodiscard]] constexpr bool startsNumber(char c) noexcept {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

/// ASCII lowercase (keywords, option keys and values are case-insensitive).
[[nodiscard]] std::string lowercase(std::string_view s);

/// What is wrong with a name's bytes, and where.
struct NameProblem {
    std::size_t offset = 0;  ///< of the first bad byte
    std::string what;        ///< "a control character (\x01)", "invalid UTF-8 (\xff)"
};

/// The first problem of a name: names are UTF-8 text (RFC 3629: no
/// overlong forms, no surrogates, nothing above U+10FFFF) without control
/// characters (U+0000-U+001F, U+007F-U+009F); nullopt when there is none.
[[nodiscard]] std::optional<NameProblem> nameProblem(std::string_view name);

/// Where '#' starts a comment. The course's program reads any non-blank
/// character as a point delimiter and any word as a name, so to keep course
/// files meaning what they mean there, '#' is a comment only where the
/// course could not read it: where an object keyword or a number is
/// expected, and at an opening delimiter unless a number follows it
/// ("#1 2#" is a point, "# text" and "#text" are comments).
enum class Comments {
    Allowed,       ///< keyword, option and number positions
    UnlessNumber,  ///< opening delimiter
    None,          ///< names and closing delimiters: '#' is an ordinary character
};

/// Reads the text the way the course's C++ `>>` extraction does: blanks
/// separate tokens, numbers end at the first character that cannot continue
/// them.
class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    [[nodiscard]] SourceLoc loc() const { return {line_, column_}; }
    /// Byte offset of the current position in the text.
    [[nodiscard]] std::size_t offset() const { return pos_; }
    [[nodiscard]] bool atEnd() const { return pos_ >= text_.size(); }
    /// Bytes of text after the current position.
    [[nodiscard]] std::size_t remaining() const { return atEnd() ? 0 : text_.size() - pos_; }
    /// Where the first comment was, if any.
    [[nodiscard]] std::optional<SourceLoc> firstComment() const { return firstComment_; }

    /// Skips blanks (and comments where `comments` allows); true if a
    /// non-blank character follows.
    bool skip(Comments comments);

    [[nodiscard]] char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

    /// The run of non-blank characters at the current position.
    [[nodiscard]] std::string_view peekWord() const {
        std::size_t end = pos_;
        while (end < text_.size() && !isBlank(text_[end])) ++end;
        return text_.substr(pos_, end - pos_);
    }

    std::string_view readWord() {
        const std::string_view w = peekWord();
        advance(w.size());
        return w;
    }

    /// The object keyword standing at the current position as a whole word,
    /// if any; looks at no more than the longest keyword's length + 1 bytes.
    [[nodiscard]] const ObjectKindInfo* keywordHere() const;

    /// A number at the current position: the longest prefix of the form
    /// [+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?, as `>>` reads it.
    /// `malformed` when an exponent mark follows without digits ("2e"),
    /// where `>>` fails.
    struct NumberText {
        std::size_t length = 0;
        bool malformed = false;
    };
    [[nodiscard]] NumberText scanNumber() const;

    [[nodiscard]] std::string_view rest(std::size_t length) const { return text_.substr(pos_, length); }

    void advance(std::size_t n);

private:
    [[nodiscard]] bool commentHere(Comments comments) const;

    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    std::optional<SourceLoc> firstComment_;
};

}  // namespace swept::swp
