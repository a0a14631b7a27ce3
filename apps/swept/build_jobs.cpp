#include "build_jobs.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <sstream>
#include <system_error>
#include <thread>

#include "console.h"
#include "swept/math/saturating.h"

namespace swept::cli {

void JobLog::append(bool error, const char* s, std::size_t n) {
    if (n == 0) return;
    if (chunks_.empty() || chunks_.back().error != error) chunks_.push_back({error, {}});
    chunks_.back().text.append(s, n);
}

JobLog::Sink::int_type JobLog::Sink::overflow(int_type c) {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    log_.append(error_, &ch, 1);
    return c;
}

std::streamsize JobLog::Sink::xsputn(const char* s, std::streamsize n) {
    log_.append(error_, s, static_cast<std::size_t>(n));
    return n;
}

void JobLog::replay(std::ostream& out, std::ostream& err) const {
    for (const Chunk& c : chunks_) {
        if (c.error) {
            out.flush();  // what came before it on a shared terminal shows before it
            err << c.text;
        } else {
            err.flush();
            out << c.text;
        }
    }
    out.flush();
    err.flush();
}

std::string JobLog::reason() const {
    std::string text;
    for (const Chunk& c : chunks_)
        if (c.error) text += c.text;
    std::istringstream lines(text);
    std::string last;
    for (std::string line; std::getline(lines, line);) {
        if (line.empty()) continue;
        const std::string tail = "nothing written";
        const bool endsWritten =
            line.size() >= tail.size() && line.compare(line.size() - tail.size(), tail.size(), tail) == 0;
        if (line.find("error:") != std::string::npos || endsWritten) return line;
        last = line;
    }
    return last.empty() ? "failed" : last;
}

void MemoryGate::acquire(std::uint64_t work) {
    std::unique_lock<std::mutex> lock(mutex_);
    // Nothing running: the job fits alone (checked before it was queued).
    freed_.wait(lock, [&] { return running_ == 0 || saturatingAdd(saturatingAdd(floor_, running_), work) <= budget_; });
    running_ += work;
}

void MemoryGate::release(std::uint64_t work) {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        running_ -= work;
    }
    freed_.notify_all();
}

void runJobs(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
             const std::function<void()>& tick) {
    std::mutex mutex;
    std::condition_variable ended;
    std::size_t endedCount = 0;  // under the mutex
    std::exception_ptr failure;  // the first exception that escaped a job, under the mutex
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) {
            std::exception_ptr thrown;
            try {
                job(k);
            } catch (...) {
                thrown = std::current_exception();
            }
            {
                const std::lock_guard<std::mutex> lock(mutex);
                if (thrown && !failure) failure = thrown;
                ++endedCount;
            }
            ended.notify_one();
        }
    };

    // The pool; joined however this function is left (a tick that throws
    // stops the jobs not yet started and waits for those running).
    struct Pool {
        std::vector<std::thread> threads;
        std::atomic<std::size_t>& next;
        std::size_t count;
        ~Pool() {
            next.store(count);
            for (std::thread& t : threads)
                if (t.joinable()) t.join();
        }
    } pool{{}, next, count};
    const std::size_t wanted = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(count, 1));
    pool.threads.reserve(wanted);
    for (std::size_t i = 0; i < wanted && count > 0; ++i) {
        try {
            pool.threads.emplace_back(work);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: those started do the rest
        }
    }
    if (pool.threads.empty()) work();  // not one thread: every job here, in order

    std::size_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex);
    while (endedCount < count) {
        ended.wait_for(lock, std::chrono::milliseconds(100), [&] { return endedCount != seen; });
        seen = endedCount;
        lock.unlock();
        tick();
        lock.lock();
    }
    lock.unlock();
    for (std::thread& t : pool.threads) t.join();
    tick();
    if (failure) std::rethrow_exception(failure);
}

std::string countText(std::uint64_t n) {
    if (n < 1000) return std::to_string(n);
    return unitText(static_cast<double>(n), 1000.0, 999.5, {"k", "M", "G", "T", "P", "E"}, "%.3g %s");
}

std::string progressLine(std::size_t done, std::size_t total, std::uint64_t triangles, double seconds) {
    constexpr std::size_t kWidth = 20;
    const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
    std::string line = "swept build: [" + std::string(filled, '=') + std::string(kWidth - filled, ' ') + "] " +
                       std::to_string(done) + "/" + std::to_string(total) + " models, " + countText(triangles) +
                       " triangles";
    if (seconds > 0.0)
        line += ", " + countText(static_cast<std::uint64_t>(static_cast<double>(triangles) / seconds)) + " triangles/s";
    // The models left at the pace of those done.
    if (done > 0 && done < total)
        line +=
            ", about " + secondsText(seconds / static_cast<double>(done) * static_cast<double>(total - done)) + " left";
    return line;
}

std::string summaryLine(std::size_t total, std::size_t failed, std::uint64_t triangles, double seconds) {
    return "swept build: " + std::to_string(total) + " models, " + std::to_string(total - failed) + " written, " +
           std::to_string(failed) + " failed, " + countText(triangles) + " triangles in " + secondsText(seconds);
}

}  // namespace swept::cli
