// A std::streambuf that writes to a file descriptor and keeps the reason of
// the first failed write (errno), which std::ofstream and std::cout lose.
#pragma once

#include <streambuf>
#include <vector>

namespace swept {

/// Buffers writes to `fd` (which it does not own or close) in 256 KiB
/// blocks; a write of more than the room left goes straight through.
/// After the first failed write(2) every later one fails too, and error()
/// keeps its errno (ENOSPC, EFBIG, EPIPE, ...), so a stream over it can say
/// why it went bad.
class FdOutputBuffer : public std::streambuf {
public:
    explicit FdOutputBuffer(int fd);
    FdOutputBuffer(const FdOutputBuffer&) = delete;
    FdOutputBuffer& operator=(const FdOutputBuffer&) = delete;

    /// errno of the first write that failed; 0 while none has.
    [[nodiscard]] int error() const noexcept { return error_; }

protected:
    int_type overflow(int_type ch) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

private:
    /// Writes [p, p + n) whole, through short writes and EINTR.
    bool writeAll(const char* p, std::size_t n);
    bool drain();

    int fd_;
    int error_ = 0;
    std::vector<char> buffer_;
};

}  // namespace swept
