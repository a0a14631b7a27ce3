#include "swept/math/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace swept {

namespace {

std::atomic<unsigned> chosen{0};        // setThreadCount's value; 0 for the default
thread_local unsigned limit = 0;        // ThreadLimit's value on this thread; 0 for none
thread_local bool insideRange = false;  // this thread runs a range: nested calls stay on it

unsigned defaultThreads() noexcept {
    static const unsigned threads = [] {
        if (const char* text = std::getenv("SWEPT_THREADS")) {
            char* end = nullptr;
            const unsigned long n = std::strtoul(text, &end, 10);
            if (end != text && *end == '\0' && n >= 1 && n <= 4096) return static_cast<unsigned>(n);
        }
        return std::max(1u, std::thread::hardware_concurrency());
    }();
    return threads;
}

}  // namespace

unsigned threadCount() noexcept {
    const unsigned set = chosen.load(std::memory_order_relaxed);
    const unsigned threads = set > 0 ? set : defaultThreads();
    return limit > 0 ? std::min(threads, limit) : threads;
}

void setThreadCount(unsigned threads) noexcept { chosen.store(threads, std::memory_order_relaxed); }

ThreadLimit::ThreadLimit(unsigned threads) noexcept : previous_(limit) { limit = std::max(1u, threads); }

ThreadLimit::~ThreadLimit() { limit = previous_; }

unsigned rangeCount(std::size_t n, std::size_t grain) noexcept {
    if (insideRange || n == 0) return 1;
    const std::size_t pieces = n / std::max<std::size_t>(grain, 1);
    return static_cast<unsigned>(std::clamp<std::size_t>(pieces, 1, threadCount()));
}

namespace detail {

void runRanges(unsigned ranges, void (*task)(void*, unsigned), void* context) {
    std::exception_ptr failure;
    std::mutex failureLock;
    auto run = [&](unsigned k) {
        insideRange = true;
        try {
            task(context, k);
        } catch (...) {
            const std::lock_guard<std::mutex> hold(failureLock);
            if (!failure) failure = std::current_exception();
        }
        insideRange = false;
    };
    std::vector<std::thread> threads;
    threads.reserve(ranges - 1);
    unsigned started = 1;
    for (; started < ranges; ++started) {
        try {
            threads.emplace_back(run, started);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: the rest run here
        }
    }
    run(0);
    for (unsigned k = started; k < ranges; ++k) run(k);
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace detail

}  // namespace swept
