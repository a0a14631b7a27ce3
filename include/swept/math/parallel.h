// Work split across threads: how the mesh builders and the writers fill a
// large mesh or file on every core. The split never changes a result: each
// element is computed the same way whichever thread computes it, so the
// output is identical, bit for bit, for any thread count.
#pragma once

#include <cstddef>
#include <utility>

namespace swept {

/// The threads that parallelFor uses: the value set by setThreadCount, else
/// the environment variable SWEPT_THREADS (a positive integer), else the
/// number of cores (std::thread::hardware_concurrency), at least 1.
unsigned threadCount() noexcept;

/// Sets threadCount() for the whole process; 0 returns to the default. Set
/// it before work starts, not while a parallelFor runs.
void setThreadCount(unsigned threads) noexcept;

/// For the calling thread and while it lives, at most `threads` threads
/// (at least 1) for the parallelFor calls it makes: what a caller that runs
/// jobs on its own threads uses so that the jobs do not each take every core.
class ThreadLimit {
public:
    explicit ThreadLimit(unsigned threads) noexcept;
    ~ThreadLimit();
    ThreadLimit(const ThreadLimit&) = delete;
    ThreadLimit& operator=(const ThreadLimit&) = delete;

private:
    unsigned previous_;
};

namespace detail {
/// Runs task(k) for k in [0, ranges), task(0) on the calling thread; an
/// exception from any task is rethrown here after all have finished.
void runRanges(unsigned ranges, void (*task)(void*, unsigned), void* context);
}  // namespace detail

/// How many ranges parallelFor(n, grain, ...) cuts [0, n) into on the
/// calling thread: one per thread, each at least `grain` long (so that small
/// work stays on the calling thread), and 1 inside a range.
unsigned rangeCount(std::size_t n, std::size_t grain) noexcept;

/// Calls body(k, begin, end) for range k of `ranges` consecutive ranges
/// that cover [0, n), range k being [n k / ranges, n (k + 1) / ranges), one
/// per thread with range 0 on the calling thread, and returns when every
/// range is done. The ranges are contiguous, so the thread that fills a part
/// of a fresh array is the one that touches its pages first. A parallelFor
/// inside a body runs on that body's thread alone. An exception thrown by a
/// body is rethrown here once all have finished.
template <class Body>
void parallelForRanges(std::size_t n, unsigned ranges, Body&& body) {
    if (ranges <= 1) {
        if (n > 0) body(0u, std::size_t(0), n);
        return;
    }
    struct Context {
        Body& body;
        std::size_t n;
        unsigned ranges;
    } context{body, n, ranges};
    detail::runRanges(
        ranges,
        [](void* c, unsigned k) {
            auto& x = *static_cast<Context*>(c);
            // n k / ranges without overflow: as quotient and remainder.
            auto at = [&](unsigned r) { return x.n / x.ranges * r + (x.n % x.ranges) * r / x.ranges; };
            x.body(k, at(k), at(k + 1));
        },
        &context);
}

/// body(begin, end) over the ranges of rangeCount(n, grain) (parallelForRanges).
template <class Body>
void parallelFor(std::size_t n, std::size_t grain, Body&& body) {
    parallelForRanges(n, rangeCount(n, grain), [&](unsigned, std::size_t begin, std::size_t end) { body(begin, end); });
}

}  // namespace swept
