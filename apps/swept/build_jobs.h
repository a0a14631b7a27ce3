// Models built as separate jobs on a few threads (`swept build A.swp B.swp
// -j N`): each job's messages kept apart and printed in the models' order,
// the memory budget shared by the jobs that run at once, and the progress
// line.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace swept::cli {

/// What one job printed, in the order it printed it: the text for standard
/// output and for standard error kept as one sequence, so that replaying it
/// gives the interleaving the job would have given printing directly. Only
/// the job's thread writes to it; only the main thread replays it, after the
/// job has ended.
class JobLog {
public:
    JobLog() : outBuf_(*this, false), errBuf_(*this, true), out_(&outBuf_), err_(&errBuf_) {}
    JobLog(const JobLog&) = delete;
    JobLog& operator=(const JobLog&) = delete;

    std::ostream& out() { return out_; }
    std::ostream& err() { return err_; }

    /// Writes what the job printed to `out` and `err`, in its order.
    void replay(std::ostream& out, std::ostream& err) const;

    /// Why the job failed, in one line: the first line of its standard error
    /// that is an error ("error:", or ending in "nothing written"), else its
    /// last line, else "failed".
    [[nodiscard]] std::string reason() const;

private:
    /// A stream buffer that appends to the log, tagged with its stream.
    class Sink : public std::streambuf {
    public:
        Sink(JobLog& log, bool error) : log_(log), error_(error) {}

    protected:
        int_type overflow(int_type c) override;
        std::streamsize xsputn(const char* s, std::streamsize n) override;

    private:
        JobLog& log_;
        bool error_;
    };
    struct Chunk {
        bool error = false;  ///< standard error, else standard output
        std::string text;
    };
    void append(bool error, const char* s, std::size_t n);

    std::vector<Chunk> chunks_;
    Sink outBuf_, errBuf_;
    std::ostream out_, err_;
};

/// The memory budget shared by the jobs that run at once: `floor` (the
/// process and what is held for every job: the models read) plus the work
/// of every running job stays within `budget`. A job waits in acquire()
/// until its work fits beside the running ones; a job that fits alone
/// (floor + work <= budget, checked before it is queued) always gets to run,
/// at the latest when nothing else runs.
class MemoryGate {
public:
    MemoryGate(std::uint64_t budget, std::uint64_t floor) : budget_(budget), floor_(floor) {}

    void acquire(std::uint64_t work);
    void release(std::uint64_t work);

private:
    std::mutex mutex_;
    std::condition_variable freed_;
    std::uint64_t budget_, floor_;
    std::uint64_t running_ = 0;  ///< the work of the jobs running now
};

/// Calls job(k) for every k in [0, count) on `threads` threads (at most
/// `count`, at least 1), each taking the next k from a shared counter, so
/// the jobs start in order. Meanwhile, on the calling thread, calls tick()
/// after each job ends and at least every 100 ms, and once more when every
/// job has ended; returns then. An exception that escapes a job is rethrown
/// here, after every thread has been joined.
void runJobs(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
             const std::function<void()>& tick);

/// A count for people, to 3 digits: "812", "51.2 k", "12.3 M", "4.05 G".
std::string countText(std::uint64_t n);

/// The progress line of `done` of `total` models, `triangles` written in
/// `seconds`: "swept build: [=====     ] 12/40 models, 3.10 M triangles,
/// 1.20 M triangles/s, about 8 s left" (the time left estimated from the
/// models done).
std::string progressLine(std::size_t done, std::size_t total, std::uint64_t triangles, double seconds);

/// The line at the end of a run of several models: "swept build: 40 models,
/// 38 written, 2 failed, 12.3 M triangles in 3.1 s".
std::string summaryLine(std::size_t total, std::size_t failed, std::uint64_t triangles, double seconds);

}  // namespace swept::cli
