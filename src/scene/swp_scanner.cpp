#include "swp_scanner.h"

namespace swept::swp {

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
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
    std::size_t i = pos_;
    const std::size_t n = text_.size();
    auto digit = [&](std::size_t k) { return k < n && text_[k] >= '0' && text_[k] <= '9'; };
    if (i < n && (text_[i] == '+' || text_[i] == '-')) ++i;
    std::size_t digits = 0;
    while (digit(i)) ++i, ++digits;
    if (i < n && text_[i] == '.') {
        ++i;
        while (digit(i)) ++i, ++digits;
    }
    if (digits == 0) return {};
    if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
        std::size_t k = i + 1;
        if (k < n && (text_[k] == '+' || text_[k] == '-')) ++k;
        if (!digit(k)) return {k - pos_, true};
        while (digit(k)) ++k;
        i = k;
    }
    return {i - pos_, false};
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
