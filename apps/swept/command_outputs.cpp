#include "command_outputs.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "console.h"
#include "subcommand.h"
#include "swept/io/printable.h"

namespace swept::cli {

CommandOutputs::~CommandOutputs() {
    if (committed_) return;
    set_.discard();
    for (auto it = madeFolders_.rbegin(); it != madeFolders_.rend(); ++it) ::rmdir(it->c_str());  // only if empty
}

bool CommandOutputs::report() {
    if (!reported_) err_ << "swept: " << set_.error() << '\n';
    reported_ = true;
    return false;
}

bool CommandOutputs::makeFolders(const std::string& path) {
    // One level at a time, to name the level that fails.
    std::string partial = !path.empty() && path[0] == '/' ? "/" : "";
    for (const std::filesystem::path& part : std::filesystem::path(path)) {
        const std::string name = part.string();
        if (name.empty() || name == "/") continue;
        partial += name;
        struct stat st {};
        if (::stat(partial.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode)) {
                err_ << "swept: cannot write into '" << printableText(partial) << "': it is not a folder\n";
                reported_ = true;
                return false;
            }
        } else if (::mkdir(partial.c_str(), 0777) == 0) {
            madeFolders_.push_back(partial);
        } else if (errno != EEXIST) {
            err_ << "swept: cannot create the folder '" << printableText(partial) << "': " << std::strerror(errno)
                 << '\n';
            reported_ = true;
            return false;
        }
        partial += '/';
    }
    return true;
}

std::optional<std::size_t> CommandOutputs::add(const std::string& path) {
    const std::optional<std::size_t> index = set_.add(path);
    if (!index) report();
    return index;
}

bool CommandOutputs::write(std::size_t index, const std::function<void(std::ostream&)>& fill) {
    return set_.write(index, fill) || report();
}

std::ostream* CommandOutputs::begin(std::size_t index) {
    std::ostream* out = set_.begin(index);
    if (!out) report();
    return out;
}

bool CommandOutputs::finish() { return set_.finish() || report(); }

bool CommandOutputs::commit(std::ostream& out, bool quiet) {
    if (!set_.commit()) return report();
    committed_ = true;
    if (quiet) return true;
    for (const std::string& path : set_.paths()) {
        out << "wrote " << printableText(path);
        struct stat st {};
        if (console().verbose && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
            out << " (" << bytesText(static_cast<std::uint64_t>(st.st_size)) << ")";
        out << '\n';
    }
    return true;
}

int writeText(const std::string& text, const std::string& path, const std::string& input, bool quiet, std::ostream& out,
              std::ostream& err) {
    if (path.empty() || path == "-") {
        out << text;
        return out ? kOk : kBadInput;  // the reason is reported once, by main
    }
    CommandOutputs files(err);
    files.protect(input);
    const std::optional<std::size_t> index = files.add(path);
    if (!index || !files.write(*index, [&](std::ostream& s) { s << text; })) return kBadInput;
    return files.commit(out, quiet) ? kOk : kBadInput;
}

std::string joinPath(const std::string& dir, const std::string& file) {
    if (dir.empty() || dir == ".") return file;
    return (std::filesystem::path(dir) / file).string();
}

}  // namespace swept::cli
