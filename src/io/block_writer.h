// A buffered writer of bytes, little-endian numbers and text for the file
// writers. What they put goes into a block of about 1 MiB; a full block is
// queued for a second thread that writes it to the stream while the next
// ones fill, so that formatting and the system's write overlap (the stream
// is only ever touched by that thread until finish()).
//
// Four blocks, so that the writing thread finds the next one waiting when
// it is done with one instead of sleeping until it is handed over (waking a
// thread costs tens of microseconds on a virtual machine, as much as
// writing a block). The blocks lie in 2 MiB regions that Linux is asked to
// back with transparent huge pages: two page faults instead of 1024. Records
// are formatted in a small staging area that stays in the cache and
// streamed into the blocks past it (claim(), advance()).
#pragma once

#include <algorithm>
#include <atomic>
#include <charconv>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <ostream>
#include <string_view>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swept::detail {

/// Scratch memory of `bytes` bytes (a multiple of 2 MiB), backed by huge
/// pages where the system has them; plain memory otherwise.
class HugeScratch {
public:
    explicit HugeScratch(std::size_t bytes) : size_(bytes) {
#if defined(__linux__)
        // Twice the size, to align the start to 2 MiB inside it.
        constexpr std::size_t kHuge = std::size_t(2) << 20;
        void* p = ::mmap(nullptr, size_ + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p != MAP_FAILED) {
            mapped_ = p;
            const auto at = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
            data_ = reinterpret_cast<char*>(at);
            (void)::madvise(data_, size_, MADV_HUGEPAGE);  // a hint: refused, the pages are small
            return;
        }
#endif
        fallback_.resize(size_);
        data_ = fallback_.data();
    }
    HugeScratch(const HugeScratch&) = delete;
    HugeScratch& operator=(const HugeScratch&) = delete;
    ~HugeScratch() {
#if defined(__linux__)
        if (mapped_) ::munmap(mapped_, size_ + (std::size_t(2) << 20));
#endif
    }
    [[nodiscard]] char* data() const noexcept { return data_; }

private:
    std::size_t size_ = 0;
    void* mapped_ = nullptr;
    char* data_ = nullptr;
    std::vector<char> fallback_;
};

class BlockWriter {
public:
    static constexpr std::size_t kRoom = 512;  ///< bytes that may follow one reserve()
    /// A block and the room after it fill 1 MiB.
    static constexpr std::size_t kBlock = (std::size_t(1) << 20) - kRoom;
    static constexpr int kBlocks = 4;

    explicit BlockWriter(std::ostream& out) : out_(out) { cursor_ = base(); }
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
            if (n >= 2048)
                streamCopy(cursor_, s.data(), n);  // a run of bytes: past the cache, as advance()
            else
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
    /// Room for `n` bytes (n <= kStage) that the caller writes itself at the
    /// pointer returned, then counts with advance(n): for records written
    /// by the thousand without a call per record. They are written into a
    /// small staging area that stays in the cache, and advance() streams
    /// them into the block past the cache (non-temporal stores): the block
    /// is then read by the writing thread from memory, as write(2) reads any
    /// buffer, instead of line by line from this core's cache, and this
    /// core does not wait for lines the writing thread still holds.
    char* claim(std::size_t n) {
        if (static_cast<std::size_t>(cursor_ - base()) + n > kBlock + kRoom) flush();
        return stage_;
    }
    void advance(std::size_t n) {
        streamCopy(cursor_, stage_, n);
        cursor_ += n;
    }
    static constexpr std::size_t kStage = std::size_t(1) << 15;
    /// Whether the host stores numbers as the files do (little-endian), so
    /// that records may be copied from memory as they are.
    static constexpr bool kLittleEndian =
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        true;
#else
        false;
#endif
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

    /// Queues the filled part of the block for the writing thread and goes
    /// on in the next block, once the thread is done with what it held.
    void flush() {
        const std::size_t used = static_cast<std::size_t>(cursor_ - base());
        if (used == 0) return;
#if defined(__SSE2__)
        _mm_sfence();  // the streamed stores reach memory before the hand-over
#endif
        hand(base(), used);
        current_ = (current_ + 1) % kBlocks;
        cursor_ = base();
        // The block is free once every piece queued before its last use is
        // written: that was kBlocks pieces ago at most.
        const std::uint64_t reuse = used_[current_];
        if (reuse > 0) waitUntil(idle_, mainWaiting_, [&] { return written_.load() >= reuse; });
    }
    /// Writes out what is buffered, waits for it, flushes the stream;
    /// false if the stream failed.
    bool finish() {
        flush();
        if (thread_.joinable()) {
            const std::uint64_t all = queued_.load();
            waitUntil(idle_, mainWaiting_, [&] { return written_.load() == all; });
            {
                std::lock_guard<std::mutex> lock(mutex_);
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
    /// memcpy past the cache where SSE2 has the stores for it.
    static void streamCopy(char* to, const char* from, std::size_t n) noexcept {
#if defined(__SSE2__)
        const std::size_t head = std::min(n, (16 - reinterpret_cast<std::uintptr_t>(to) % 16) % 16);
        std::memcpy(to, from, head);
        std::size_t k = head;
        for (; k + 16 <= n; k += 16)
            _mm_stream_si128(reinterpret_cast<__m128i*>(to + k),
                             _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + k)));
        std::memcpy(to + k, from + k, n - k);
#else
        std::memcpy(to, from, n);
#endif
    }
    /// Queues `n` bytes at `data` for the writing thread.
    void hand(const char* data, std::size_t n) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            queue_.push_back({data, n});
            ++queued_;
            if (data == base()) used_[current_] = queued_.load();
            if (!thread_.joinable()) thread_ = std::thread([this] { writeBlocks(); });
        }
        wake(work_, writerWaiting_);
    }
    /// Waits until `ready()`, asleep on `cv` with `waiting` set (the other
    /// thread wakes it through wake(), which notifies only a thread that
    /// may be asleep).
    template <class Ready>
    void waitUntil(std::condition_variable& cv, std::atomic<bool>& waiting, const Ready& ready) {
        if (ready()) return;
        std::unique_lock<std::mutex> lock(mutex_);
        waiting.store(true);  // before ready() is looked at again: wake() sees one or the other
        cv.wait(lock, ready);
        waiting.store(false);
    }
    /// Wakes the thread asleep in waitUntil on `cv`, if it is.
    void wake(std::condition_variable& cv, const std::atomic<bool>& waiting) {
        if (!waiting.load()) return;
        { std::lock_guard<std::mutex> lock(mutex_); }  // it is in cv.wait, or has not looked yet
        cv.notify_one();
    }
    char* base() { return scratch_.data() + static_cast<std::size_t>(current_) * (kBlock + kRoom); }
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
        for (std::uint64_t taken = 0;; ++taken) {
            waitUntil(work_, writerWaiting_, [&] { return queued_.load() > taken || stop_.load(); });
            Piece piece{};
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (queued_.load() == taken) return;  // stopped
                piece = queue_[taken];
            }
            if (out_) out_.write(piece.data, static_cast<std::streamsize>(piece.size));
            ++written_;
            wake(idle_, mainWaiting_);
        }
    }

    struct Piece {
        const char* data;
        std::size_t size;
    };

    std::ostream& out_;
    HugeScratch scratch_{static_cast<std::size_t>(kBlocks) * (kBlock + kRoom)};
    alignas(64) char stage_[kStage];
    int current_ = 0;
    char* cursor_ = nullptr;
    std::mutex mutex_;
    std::condition_variable work_, idle_;
    std::vector<Piece> queue_;                ///< every piece queued, in order
    std::atomic<std::uint64_t> queued_{0};    ///< pieces queued
    std::atomic<std::uint64_t> written_{0};   ///< pieces written
    std::uint64_t used_[kBlocks] = {};        ///< the count queued_ had when each block was last queued
    std::atomic<bool> writerWaiting_{false};  ///< asleep, or about to be, for a piece
    std::atomic<bool> mainWaiting_{false};    ///< asleep, or about to be, for a block
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace swept::detail
