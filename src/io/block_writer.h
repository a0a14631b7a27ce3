// A buffered writer of bytes, little-endian numbers and text for the file
// writers: what they put goes into a large block that is written to the
// stream when full, so writing is bounded by the stream, not by the calls.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string_view>
#include <vector>

namespace swept::detail {

class BlockWriter {
public:
    static constexpr std::size_t kBlock = std::size_t(1) << 20;
    static constexpr std::size_t kRoom = 512;  ///< bytes that may follow one reserve()

    explicit BlockWriter(std::ostream& out) : out_(out), buffer_(kBlock + kRoom), cursor_(buffer_.data()) {}
    BlockWriter(const BlockWriter&) = delete;
    BlockWriter& operator=(const BlockWriter&) = delete;
    ~BlockWriter() { flush(); }

    /// Makes room for kRoom bytes.
    void reserve() {
        if (static_cast<std::size_t>(cursor_ - buffer_.data()) >= kBlock) flush();
    }
    void text(std::string_view s) {
        while (!s.empty()) {
            reserve();
            const std::size_t room = buffer_.size() - static_cast<std::size_t>(cursor_ - buffer_.data());
            const std::size_t n = s.size() < room ? s.size() : room;
            std::memcpy(cursor_, s.data(), n);
            cursor_ += n;
            s.remove_prefix(n);
        }
    }
    // After reserve(): at most kRoom bytes in all.
    void byte(std::uint8_t b) { *cursor_++ = static_cast<char>(b); }
    void u16(std::uint16_t v) { little(v); }
    void u32(std::uint32_t v) { little(v); }
    void f32(float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        little(bits);
    }
    /// The shortest decimal that reads back as the same float.
    void decimal(float v) { cursor_ = std::to_chars(cursor_, end(), v).ptr; }
    void whole(std::uint64_t v) { cursor_ = std::to_chars(cursor_, end(), v).ptr; }
    void put(char c) { *cursor_++ = c; }

    void flush() {
        const std::size_t used = static_cast<std::size_t>(cursor_ - buffer_.data());
        if (used > 0) out_.write(buffer_.data(), static_cast<std::streamsize>(used));
        cursor_ = buffer_.data();
    }
    /// Writes out what is buffered; false if the stream failed.
    bool finish() {
        flush();
        out_.flush();
        return static_cast<bool>(out_);
    }

private:
    char* end() { return buffer_.data() + buffer_.size(); }
    template <class U>
    void little(U v) {
        for (std::size_t k = 0; k < sizeof(U); ++k) *cursor_++ = static_cast<char>((v >> (8 * k)) & 0xffu);
    }

    std::ostream& out_;
    std::vector<char> buffer_;
    char* cursor_;
};

}  // namespace swept::detail
