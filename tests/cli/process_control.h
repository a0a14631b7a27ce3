// Running the swept program the way the fault tests need: its standard
// streams on chosen files, resource limits set in the child before exec,
// and the child's id, to signal it while it works.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace swept::test {

/// How to start the program.
struct SpawnOptions {
    std::string stdinPath = "/dev/null";
    std::string stdoutPath;                 ///< "" for a file in a fresh folder (read back by wait)
    std::string stderrPath;                 ///< "" likewise
    rlim_t fileSizeLimit = RLIM_INFINITY;   ///< RLIMIT_FSIZE, with SIGXFSZ ignored
    rlim_t openFilesLimit = RLIM_INFINITY;  ///< RLIMIT_NOFILE
};

/// A started swept process.
struct Spawned {
    pid_t pid = -1;
    std::string outPath, errPath;  ///< read back by waitFor when the test made them
    bool readOut = true, readErr = true;
};

/// How a process ended.
struct Ended {
    int exitCode = -1;  ///< -1 unless it exited
    int signal = 0;     ///< the signal that ended it, else 0
    std::string out, err;
};

inline Spawned spawnSwept(const std::vector<std::string>& args, const SpawnOptions& options = {}) {
    Spawned s;
    const std::string dir = makeTempDir();
    s.outPath = options.stdoutPath.empty() ? dir + "/out" : options.stdoutPath;
    s.errPath = options.stderrPath.empty() ? dir + "/err" : options.stderrPath;
    s.readOut = options.stdoutPath.empty();  // never read a device such as /dev/full back
    s.readErr = options.stderrPath.empty();
    std::vector<std::string> argv = {SWEPT_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    s.pid = ::fork();
    if (s.pid == 0) {
        // The child: only async-signal-safe calls until exec.
        const int in = ::open(options.stdinPath.c_str(), O_RDONLY);
        const int out = ::open(s.outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int err = ::open(s.errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (in < 0 || out < 0 || err < 0) ::_exit(126);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        if (options.fileSizeLimit != RLIM_INFINITY) {
            ::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{options.fileSizeLimit, options.fileSizeLimit};
            ::setrlimit(RLIMIT_FSIZE, &limit);
        }
        if (options.openFilesLimit != RLIM_INFINITY) {
            const rlimit limit{options.openFilesLimit, options.openFilesLimit};
            ::setrlimit(RLIMIT_NOFILE, &limit);
        }
        ::execv(cargv[0], cargv.data());
        ::_exit(127);
    }
    return s;
}

inline Ended waitFor(const Spawned& s) {
    Ended e;
    int status = 0;
    if (::waitpid(s.pid, &status, 0) == s.pid) {
        if (WIFEXITED(status)) e.exitCode = WEXITSTATUS(status);
        if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
    }
    if (s.readOut) e.out = readFile(s.outPath).value_or("");
    if (s.readErr) e.err = readFile(s.errPath).value_or("");
    return e;
}

inline Ended runWith(const std::vector<std::string>& args, const SpawnOptions& options) {
    return waitFor(spawnSwept(args, options));
}

/// The names in `dir` (not . and ..), sorted.
inline std::vector<std::string> entriesOf(const std::string& dir) {
    std::vector<std::string> names;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d)) {
            const std::string n = e->d_name;
            if (n != "." && n != "..") names.push_back(n);
        }
        ::closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

/// The names in `dir` that are swept's temporaries (.swept-*.tmp).
inline std::vector<std::string> temporariesIn(const std::string& dir) {
    std::vector<std::string> out;
    for (const std::string& n : entriesOf(dir))
        if (n.rfind(".swept-", 0) == 0 || n.find(".tmp-") != std::string::npos) out.push_back(n);
    return out;
}

/// The file type bits of `path` (lstat: a link is a link), or 0.
inline mode_t fileType(const std::string& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

}  // namespace swept::test
