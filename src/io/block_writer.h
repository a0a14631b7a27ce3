// A buffered writer of bytes, little-endian numbers and text for the file
// writers. What they put goes into a block of 256 KiB; a full block is
// queued for a second thread that writes it to the stream while the next
// ones fill, so that formatting and the system's write overlap (the stream
// is only ever touched by that thread until finish()).
//
// Eight blocks, 2 MiB in all, so that the writing thread finds the next one
// waiting when it is done with one instead of sleeping until it is handed
// over (waking a thread costs tens of microseconds on a virtual machine).
// The ring is small enough to stay in the caches, so that write(2) copies a
// block from the cache rather than from memory. It lies in a 2 MiB region
// that Linux is asked to back with a transparent huge page.
//
// The long runs of fixed-size records that make up a binary file
// (records()) go another way into a temporary file: every thread formats
// blocks of them in a buffer of its own and writes each at its place with
// pwrite(2), the threads taking the blocks in turn. write(2) then copies
// from the cache of the thread that formatted the block, as it does a
// buffer it is given again and again, and the formatting of one block hides
// behind the writing of another. On the W3 mesh that is about a tenth of
// write(2)'s rate faster than the ring (bench/README.md, W5F).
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

#include "swept/io/fd_output.h"
#include "swept/math/parallel.h"

#if defined(__linux__)
#include <sys/mman.h>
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
    /// A block and the room after it fill 256 KiB.
    static constexpr std::size_t kBlock = (std::size_t(1) << 18) - kRoom;
    static constexpr int kBlocks = 8;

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
            std::memcpy(cursor_, s.data(), n);
            cursor_ += n;
            s.remove_prefix(n);
        }
    }
    /// Room for `n` bytes (n <= kClaim) that the caller writes itself at
    /// the pointer returned, then counts with advance(n): for records
    /// written by the thousand without a call per record.
    char* claim(std::size_t n) {
        if (static_cast<std::size_t>(cursor_ - base()) + n > kBlock + kRoom) flush();
        return cursor_;
    }
    void advance(std::size_t n) { cursor_ += n; }
    static constexpr std::size_t kClaim = std::size_t(1) << 15;

    /// `count` records of `size` bytes each (size <= kClaim), formatted by
    /// fill(first, last, into): the records [first, last) at `into`, in the
    /// file's byte order (putLittle). The same bytes whichever way they go:
    /// through the blocks, or, for kPositionalBytes or more into a
    /// temporary file (FdOutputBuffer::positional) with more than one
    /// thread, formatted and written with pwrite(2) on every thread.
    template <class Fill>
    void records(std::uint64_t count, std::size_t size, const Fill& fill) {
        if (count * size >= kPositionalBytes && writeAtPlaces(count, size, fill)) return;
        const std::uint64_t perClaim = kClaim / size;
        for (std::uint64_t first = 0; first < count;) {
            const std::uint64_t last = std::min(count, first + perClaim);
            const std::size_t bytes = static_cast<std::size_t>(last - first) * size;
            fill(first, last, claim(bytes));
            advance(bytes);
            first = last;
        }
    }
    static constexpr std::uint64_t kPositionalBytes = std::uint64_t(4) << 20;
    /// The records one thread formats and writes at a time.
    static constexpr std::size_t kPlaceBlock = std::size_t(1) << 18;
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
        hand(base(), used);
        current_ = (current_ + 1) % kBlocks;
        cursor_ = base();
        // The block is free once every piece queued before its last use is
        // written: that was kBlocks pieces ago at most.
        const std::uint64_t reuse = used_[current_];
        if (reuse > 0) waitUntil(idle_, mainWaiting_, [&] { return written_.load() >= reuse; });
    }
    /// Writes out what is buffered and waits for it: the stream holds
    /// everything put so far.
    void drain() {
        flush();
        const std::uint64_t all = queued_.load();
        waitUntil(idle_, mainWaiting_, [&] { return written_.load() == all; });
    }
    /// Writes out what is buffered, waits for it, flushes the stream;
    /// false if the stream failed.
    bool finish() {
        flush();
        if (thread_.joinable()) {
            drain();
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
    /// records() on every thread with pwrite(2), if the stream is a
    /// positional file and there are threads for it; false (nothing
    /// written) otherwise.
    template <class Fill>
    bool writeAtPlaces(std::uint64_t count, std::size_t size, const Fill& fill) {
        auto* file = dynamic_cast<FdOutputBuffer*>(out_.rdbuf());
        if (!file || !file->positional()) return false;
        const std::uint64_t perBlock = kPlaceBlock / size;
        const std::uint64_t blocks = (count + perBlock - 1) / perBlock;
        const unsigned threads = rangeCount(static_cast<std::size_t>(blocks), 4);
        if (threads < 2) return false;
        drain();
        const std::int64_t at = file->position();
        if (at < 0) return false;  // a write failed already: the blocks carry on failing
        parallelForRanges(threads, threads, [&](unsigned k, std::size_t, std::size_t) {
            std::vector<char> own(static_cast<std::size_t>(perBlock) * size);  // this thread's, in its cache
            for (std::uint64_t b = k; b < blocks; b += threads) {
                const std::uint64_t first = b * perBlock, last = std::min(count, first + perBlock);
                fill(first, last, own.data());
                if (!file->writeAt(own.data(), static_cast<std::size_t>(last - first) * size,
                                   static_cast<std::uint64_t>(at) + first * size))
                    return;
            }
        });
        if (file->error() != 0 || !file->seek(static_cast<std::uint64_t>(at) + count * size))
            out_.setstate(std::ios::badbit);
        return true;
    }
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
    /// Queues `n` bytes at `data` for the writing thread.
    void hand(const char* data, std::size_t n) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            queue_.push_back({data, n});
            ++queued_;
            used_[current_] = queued_.load();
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

/// `n` floats or 32-bit words from `from` to `to` in little-endian order,
/// for the fill of BlockWriter::records; returns the byte after them.
template <class U>
inline char* putLittle(char* to, const U* from, std::size_t n) noexcept {
    static_assert(sizeof(U) == 4, "four-byte words");
    if constexpr (BlockWriter::kLittleEndian) {
        std::memcpy(to, from, n * 4);
        return to + n * 4;
    } else {
        for (std::size_t k = 0; k < n; ++k) {
            std::uint32_t bits;
            std::memcpy(&bits, &from[k], 4);
            for (std::size_t j = 0; j < 4; ++j) *to++ = static_cast<char>((bits >> (8 * j)) & 0xffu);
        }
        return to;
    }
}

}  // namespace swept::detail
