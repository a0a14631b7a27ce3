// A std::streambuf that writes to a file descriptor and keeps the reason of
// the first failed write (errno), which std::ofstream and std::cout lose.
#pragma once

#include <atomic>
#include <cstdint>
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
    /// With `positional`, `fd` is a regular file that this buffer alone
    /// writes (a temporary file of OutputSet), so that writeAt may put bytes
    /// anywhere in it.
    explicit FdOutputBuffer(int fd, bool positional = false);
    FdOutputBuffer(const FdOutputBuffer&) = delete;
    FdOutputBuffer& operator=(const FdOutputBuffer&) = delete;

    /// errno of the first write that failed; 0 while none has.
    [[nodiscard]] int error() const noexcept { return error_.load(); }

    [[nodiscard]] bool positional() const noexcept { return positional_; }
    /// Where the next byte goes, once what is buffered is written: -1 if
    /// the buffer is not positional or a write has failed.
    [[nodiscard]] std::int64_t position();
    /// Writes [p, p + n) at `offset` (pwrite(2), whole); for a positional
    /// buffer, from several threads at once. False on failure, the first
    /// of which error() keeps.
    bool writeAt(const char* p, std::size_t n, std::uint64_t offset);
    /// Makes `offset` the place of the next byte (after writeAt's).
    bool seek(std::uint64_t offset);

protected:
    int_type overflow(int_type ch) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

private:
    /// Writes [p, p + n) whole, through short writes and EINTR.
    bool writeAll(const char* p, std::size_t n);
    /// The same at `offset` with pwrite(2), or at the end for offset < 0.
    bool writeWhole(const char* p, std::size_t n, std::int64_t offset);
    bool drain();

    void failWith(int error) noexcept;

    int fd_;
    bool positional_;
    std::atomic<int> error_{0};
    std::vector<char> buffer_;
};

}  // namespace swept
