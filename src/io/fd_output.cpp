#include "swept/io/fd_output.h"

#include <cerrno>
#include <cstring>

#include <unistd.h>

namespace swept {

namespace {
constexpr std::size_t kBufferBytes = std::size_t(1) << 18;
}

FdOutputBuffer::FdOutputBuffer(int fd, bool positional) : fd_(fd), positional_(positional), buffer_(kBufferBytes) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool FdOutputBuffer::writeAll(const char* p, std::size_t n) { return writeWhole(p, n, -1); }

bool FdOutputBuffer::writeWhole(const char* p, std::size_t n, std::int64_t offset) {
    while (n > 0 && error_.load() == 0) {
        const ssize_t w = offset < 0 ? ::write(fd_, p, n) : ::pwrite(fd_, p, n, off_t(offset));
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            failWith(w < 0 ? errno : EIO);
            return false;
        }
        p += w;
        n -= std::size_t(w);
        if (offset >= 0) offset += w;
    }
    return error_.load() == 0;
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

void FdOutputBuffer::failWith(int error) noexcept {
    int none = 0;
    error_.compare_exchange_strong(none, error);
}

std::int64_t FdOutputBuffer::position() {
    if (!positional_ || !drain()) return -1;
    const off_t at = ::lseek(fd_, 0, SEEK_CUR);
    if (at < 0) failWith(errno);
    return at;
}

bool FdOutputBuffer::writeAt(const char* p, std::size_t n, std::uint64_t offset) {
    return writeWhole(p, n, std::int64_t(offset));
}

bool FdOutputBuffer::seek(std::uint64_t offset) {
    if (::lseek(fd_, off_t(offset), SEEK_SET) >= 0) return true;
    failWith(errno);
    return false;
}

}  // namespace swept
