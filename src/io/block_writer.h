// A buffered writer of bytes, little-endian numbers and text for the file
// writers. What they put goes into a 1 MiB block; a full block is handed to
// a second thread that writes it to the stream while the next one fills,
// so that formatting and the system's write overlap (the stream is only
// ever touched by that thread until finish()).
#pragma once

#include <charconv>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <ostream>
#include <string_view>
#include <thread>
#include <vector>

namespace swept::detail {

class BlockWriter {
public:
    static constexpr std::size_t kBlock = std::size_t(1) << 20;
    static constexpr std::size_t kRoom = 512;  ///< bytes that may follow one reserve()

    explicit BlockWriter(std::ostream& out) : out_(out) {
        for (std::vector<char>& b : buffers_) b.resize(kBlock + kRoom);
        cursor_ = buffers_[0].data();
    }
    BlockWriter(const BlockWriter&) = delete;
    BlockWriter& operator=(const BlockWriter&) = delete;
    ~BlockWriter() { finish(); }

    /// Makes room for kRoom bytes.
    void reserve() {
        if (static_cast<std::size_t>(cursor_ - base()) >= kBlock) flush();
    }
    void text(std::string_view s) {
        while (!s.empty()) {
            reserve();
            const std::size_t room = kBlock + kRoom - static_cast<std::size_t>(cursor_ - base());
            const std::size_t n = s.size() < room ? s.size() : room;
            std::memcpy(cursor_, s.data(), n);
            cursor_ += n;
            s.remove_prefix(n);
        }
    }
    /// `n` bytes from `p`. A run of a block or more is handed to the
    /// writing thread as it is, without a copy: its bytes must stay as they
    /// are until finish().
    void bytes(const void* p, std::size_t n) {
        if (n < kBlock) return text(std::string_view(static_cast<const char*>(p), n));
        flush();
        hand(static_cast<const char*>(p), n);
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
    /// `n` floats or 32-bit words (n <= kRoom / 4), little-endian.
    void floats(const float* v, std::size_t n) { words(v, n); }
    void u32s(const std::uint32_t* v, std::size_t n) { words(v, n); }
    /// The shortest decimal that reads back as the same float.
    void decimal(float v) { cursor_ = std::to_chars(cursor_, end(), v).ptr; }
    void whole(std::uint64_t v) { cursor_ = std::to_chars(cursor_, end(), v).ptr; }
    void put(char c) { *cursor_++ = c; }

    /// Hands the filled part of the block to the writing thread (after the
    /// block before it is written) and goes on in the other block.
    void flush() {
        const std::size_t used = static_cast<std::size_t>(cursor_ - base());
        if (used == 0) return;
        hand(base(), used);
        current_ ^= 1;
        cursor_ = base();
    }
    /// Writes out what is buffered, waits for it, flushes the stream;
    /// false if the stream failed.
    bool finish() {
        flush();
        if (thread_.joinable()) {
            {
                std::unique_lock<std::mutex> lock(mutex_);
                idle_.wait(lock, [&] { return pending_ == 0; });
                stop_ = true;
            }
            work_.notify_one();
            thread_.join();
        }
        out_.flush();
        return static_cast<bool>(out_);
    }

private:
    template <class U>
    void words(const U* v, std::size_t n) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        std::memcpy(cursor_, v, n * sizeof(U));  // the host's order is the file's
        cursor_ += n * sizeof(U);
#else
        for (std::size_t k = 0; k < n; ++k) {
            std::uint32_t bits;
            std::memcpy(&bits, &v[k], sizeof bits);
            little(bits);
        }
#endif
    }
    /// Gives `n` bytes at `data` to the writing thread, once it has written
    /// what it had.
    void hand(const char* data, std::size_t n) {
        std::unique_lock<std::mutex> lock(mutex_);
        idle_.wait(lock, [&] { return pending_ == 0; });
        pendingData_ = data;
        pending_ = n;
        if (!thread_.joinable()) thread_ = std::thread([this] { writeBlocks(); });
        lock.unlock();
        work_.notify_one();
    }
    char* base() { return buffers_[current_].data(); }
    char* end() { return base() + kBlock + kRoom; }
    template <class U>
    void little(U v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        std::memcpy(cursor_, &v, sizeof v);  // the host's order is the file's
        cursor_ += sizeof v;
#else
        for (std::size_t k = 0; k < sizeof(U); ++k) *cursor_++ = static_cast<char>((v >> (8 * k)) & 0xffu);
#endif
    }
    void writeBlocks() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            work_.wait(lock, [&] { return pending_ > 0 || stop_; });
            if (pending_ == 0) return;  // stopped
            const char* data = pendingData_;
            const std::size_t n = pending_;
            lock.unlock();
            if (out_) out_.write(data, static_cast<std::streamsize>(n));
            lock.lock();
            pending_ = 0;
            idle_.notify_one();
        }
    }

    std::ostream& out_;
    std::vector<char> buffers_[2];
    int current_ = 0;
    char* cursor_ = nullptr;
    std::mutex mutex_;
    std::condition_variable work_, idle_;
    const char* pendingData_ = nullptr;
    std::size_t pending_ = 0;  ///< bytes handed over and not yet written
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace swept::detail
