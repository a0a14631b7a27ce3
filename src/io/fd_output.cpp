#include "swept/io/fd_output.h"

#include <cerrno>
#include <cstring>

#include <unistd.h>

namespace swept {

namespace {
constexpr std::size_t kBufferBytes = std::size_t(1) << 18;
}

FdOutputBuffer::FdOutputBuffer(int fd) : fd_(fd), buffer_(kBufferBytes) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool FdOutputBuffer::writeAll(const char* p, std::size_t n) {
    if (error_ != 0) return false;
    while (n > 0) {
        const ssize_t w = ::write(fd_, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            error_ = w < 0 ? errno : EIO;
            return false;
        }
        p += w;
        n -= std::size_t(w);
    }
    return true;
}

bool FdOutputBuffer::drain() {
    const std::size_t n = std::size_t(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return writeAll(buffer_.data(), n);
}

FdOutputBuffer::int_type FdOutputBuffer::overflow(int_type ch) {
    if (!drain()) return traits_type::eof();
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
    return ch;
}

std::streamsize FdOutputBuffer::xsputn(const char* s, std::streamsize n) {
    const auto room = epptr() - pptr();
    if (n <= room) {
        std::memcpy(pptr(), s, std::size_t(n));
        pbump(int(n));
        return n;
    }
    // Larger than the room left: what is buffered, then these bytes directly.
    if (!drain() || !writeAll(s, std::size_t(n))) return 0;
    return n;
}

int FdOutputBuffer::sync() { return drain() ? 0 : -1; }

}  // namespace swept
