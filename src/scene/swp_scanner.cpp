#include "swp_scanner.h"

#include <cstdint>

#include "swept/math/number_text.h"
#include "swp_messages.h"

namespace swept::swp {

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

std::optional<NameProblem> nameProblem(std::string_view name) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(name[i]); };
    const auto hexOf = [&](std::size_t i, std::size_t n) {
        std::string s;
        for (std::size_t k = i; k < i + n && k < name.size(); ++k) s += printableByte(name[k]);
        return s;
    };
    for (std::size_t i = 0; i < name.size();) {
        const unsigned char b = byte(i);
        // The length of the sequence and the smallest code point it may encode.
        std::size_t n = 1;
        std::uint32_t cp = b, least = 0;
        if (b >= 0xc0 && b < 0xe0)
            n = 2, cp = b & 0x1fu, least = 0x80;
        else if (b >= 0xe0 && b < 0xf0)
            n = 3, cp = b & 0x0fu, least = 0x800;
        else if (b >= 0xf0 && b < 0xf8)
            n = 4, cp = b & 0x07u, least = 0x10000;
        else if (b >= 0x80)
            return NameProblem{i, "invalid UTF-8 (" + hexOf(i, 1) + ")"};
        if (i + n > name.size()) return NameProblem{i, "invalid UTF-8 (" + hexOf(i, n) + ", cut short)"};
        for (std::size_t k = 1; k < n; ++k) {
            if ((byte(i + k) & 0xc0u) != 0x80u) return NameProblem{i, "invalid UTF-8 (" + hexOf(i, k + 1) + ")"};
            cp = (cp << 6) | (byte(i + k) & 0x3fu);
        }
        if (cp < least || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
            return NameProblem{i, "invalid UTF-8 (" + hexOf(i, n) + ")"};
        if (cp < 0x20 || (cp >= 0x7f && cp <= 0x9f)) return NameProblem{i, "a control character (" + hexOf(i, n) + ")"};
        i += n;
    }
    return std::nullopt;
}

bool Scanner::skip(Comments comments) {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (isBlank(c)) {
            advance(1);
        } else if (c == '#' && commentHere(comments)) {
            if (!firstComment_) firstComment_ = loc();
            while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
        } else {
            return true;
        }
    }
    return false;
}

const ObjectKindInfo* Scanner::keywordHere() const {
    const std::size_t longest = maxKeywordLength();
    std::size_t end = pos_;
    while (end < text_.size() && !isBlank(text_[end])) {
        if (++end - pos_ > longest) return nullptr;
    }
    return kindOfKeyword(text_.substr(pos_, end - pos_));
}

Scanner::NumberText Scanner::scanNumber() const {
    const DecimalPrefix prefix = decimalPrefix(text_.substr(pos_));
    return {prefix.length, prefix.malformed};
}

void Scanner::advance(std::size_t n) {
    for (std::size_t k = 0; k < n && pos_ < text_.size(); ++k, ++pos_) {
        if (text_[pos_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
    }
}

bool Scanner::commentHere(Comments comments) const {
    switch (comments) {
        case Comments::Allowed:
            return true;
        case Comments::UnlessNumber:
            return pos_ + 1 >= text_.size() || !startsNumber(text_[pos_ + 1]);
        case Comments::None:
            return false;
    }
    return false;
}

}  // namespace swept::swp
