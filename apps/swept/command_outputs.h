// The files one command writes, put in place together at the end (a
// failure anywhere leaves every existing file as it was; io/output_set.h),
// with the command's messages: what `build`, `demo`, `render`, `svg`,
// `sample` and `flatten` share.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "swept/io/output_set.h"

namespace swept::cli {

/// A command's output files: OutputSet, reporting each failure once on
/// `err` as "swept: MESSAGE", and "wrote PATH" on commit unless quiet.
/// Folders made for the outputs (makeFolders) are removed again, if still
/// empty, when the outputs are not committed.
/// One object is used by one thread at a time; several, on several threads,
/// do not share state (the temporaries' registry behind OutputSet is safe to
/// use from any thread: io/temporary_files.h). Folders that several of them
/// write into are made first, by one object on one thread, so that none of
/// them removes a folder another is writing into.
class CommandOutputs {
public:
    explicit CommandOutputs(std::ostream& err) : err_(err) {}
    CommandOutputs(const CommandOutputs&) = delete;
    CommandOutputs& operator=(const CommandOutputs&) = delete;
    ~CommandOutputs();

    /// An input of the command that no output may replace ("-": standard input).
    void protect(const std::string& input) { set_.protect(input); }
    /// Creates `path` and the folders above it that are missing; false,
    /// with a message naming the one that could not be made or is a file.
    bool makeFolders(const std::string& path);
    /// Keeps the folders made (makeFolders) when nothing is committed: they
    /// hold what other objects committed.
    void keepFolders() { madeFolders_.clear(); }
    std::optional<std::size_t> add(const std::string& path);
    bool write(std::size_t index, const std::function<void(std::ostream&)>& fill);
    std::ostream* begin(std::size_t index);
    bool finish();
    void drop(std::size_t index) { set_.drop(index); }
    /// Puts every output in place; "wrote PATH" for each on `out` unless quiet.
    bool commit(std::ostream& out, bool quiet);

private:
    bool report();

    std::ostream& err_;
    OutputSet set_;
    std::vector<std::string> madeFolders_;
    bool reported_ = false;
    bool committed_ = false;
};

/// Writes `text` to `path` ("-" or "" for `out`, standard output) as the
/// command's one output, never over the input `input`; kOk, or kBadInput
/// with a message when it cannot.
int writeText(const std::string& text, const std::string& path, const std::string& input, bool quiet, std::ostream& out,
              std::ostream& err);

/// FILE inside DIR ("." and "" mean the current directory: FILE itself).
std::string joinPath(const std::string& dir, const std::string& file);

}  // namespace swept::cli
