// Faults during a write: a run killed with SIGKILL at random points, stopped
// by SIGINT or SIGTERM, a file-size limit (a full disk), an unwritable
// folder. Afterwards every target is its old file or the new one, whole,
// and no temporary is left (a killed run's by the next run).
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "process_control.h"
#include "test_support.h"

namespace swept::test {
namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// A model of `surfaces` tori named s1, s2, ... of n x n samples each.
std::string tori(int surfaces, int n) {
    std::string m = "circ profile " + std::to_string(n) + " 0.5\ncirc path " + std::to_string(n) + " 2\n";
    for (int i = 1; i <= surfaces; ++i) m += "gcyl s" + std::to_string(i) + " profile path\n";
    return m;
}

/// The bytes of every file of `dir`, by name (temporaries included).
std::map<std::string, std::string> contentsOf(const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const std::string& n : entriesOf(dir)) out[n] = readFile(dir + "/" + n).value_or("<unreadable>");
    return out;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// Waits until `dir` holds one of swept's temporaries (or `limit` seconds pass).
bool waitForTemporary(const std::string& dir, double limit) {
    const auto start = std::chrono::steady_clock::now();
    while (secondsSince(start) < limit) {
        if (!temporariesIn(dir).empty()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
}

/// One kill -9 scenario: `args` (with OUT) writes targets in `dir`; the old
/// files come from the `oldModel`, the new from `newModel`.
void killAtRandomPoints(const std::string& oldModel, const std::string& newModel, const std::vector<std::string>& args,
                        const std::string& target, const std::string& dir, int kills) {
    auto command = [&](const std::string& model) {
        std::vector<std::string> a = args;
        for (std::string& s : a) s = s == "MODEL" ? model : s == "OUT" ? target : s;
        return a;
    };
    // The new files, known good: a run to the end, timed.
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(runSwept(command(newModel)).status, 0);
    const double duration = secondsSince(t0);
    const std::map<std::string, std::string> fresh = contentsOf(dir);
    ASSERT_FALSE(fresh.empty());
    ASSERT_EQ(runSwept(command(oldModel)).status, 0);
    const std::map<std::string, std::string> old = contentsOf(dir);
    ASSERT_EQ(old.size(), fresh.size());

    std::mt19937 rng(9);
    std::uniform_real_distribution<double> when(0.0, 1.1 * duration);
    int leftTemporaries = 0;
    for (int k = 0; k < kills; ++k) {
        const double at = when(rng);
        SCOPED_TRACE("killed after " + std::to_string(at) + " s of " + std::to_string(duration));
        const Spawned s = spawnSwept(command(newModel));
        std::this_thread::sleep_for(std::chrono::duration<double>(at));
        ::kill(s.pid, SIGKILL);
        waitFor(s);
        // Every target old or new, whole.
        std::size_t stale = 0;
        for (const auto& [name, bytes] : contentsOf(dir)) {
            if (name.rfind(".swept-", 0) == 0) {
                ++stale;
                continue;
            }
            ASSERT_TRUE(old.count(name)) << "unexpected file " << name;
            EXPECT_TRUE(bytes == old.at(name) || bytes == fresh.at(name)) << name << " is neither old nor new";
        }
        leftTemporaries += stale > 0;
        // The next run that writes the targets removes the killed run's temporaries.
        ASSERT_EQ(runSwept(command(oldModel)).status, 0);
        EXPECT_EQ(contentsOf(dir), old);
    }
    std::cout << "[ measure  ] " << kills << " kills in a run of " << duration << " s; " << leftTemporaries
              << " left a temporary, removed by the next run\n";
}

TEST(Fault, KillNineWhileWritingOneFileLeavesItOldOrNewAndTheNextRunCleansUp) {
    const std::string dir = makeTempDir();
    const std::string oldModel = writeFile(dir, "old.swp", tori(1, 40));
    const std::string newModel = writeFile(dir, "new.swp", tori(1, 420));
    ASSERT_EQ(::mkdir((dir + "/out").c_str(), 0700), 0);
    killAtRandomPoints(oldModel, newModel, {"build", "MODEL", "-o", "OUT", "-q"}, dir + "/out/all.obj", dir + "/out",
                       5);
}

TEST(Fault, KillNineWhileWritingAFolderLeavesEachFileOldOrNewAndTheNextRunCleansUp) {
    const std::string dir = makeTempDir();
    const std::string oldModel = writeFile(dir, "old.swp", tori(4, 40));
    const std::string newModel = writeFile(dir, "new.swp", tori(4, 220));
    ASSERT_EQ(::mkdir((dir + "/out").c_str(), 0700), 0);
    killAtRandomPoints(oldModel, newModel, {"build", "MODEL", "-o", "OUT", "-q"}, dir + "/out/", dir + "/out", 5);
}

TEST(Fault, InterruptAndTerminateLeaveNoTemporary) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", tori(4, 220));
    ASSERT_EQ(::mkdir((dir + "/out").c_str(), 0700), 0);
    writeFile(dir + "/out", "s1.obj", "old\n");
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        SCOPED_TRACE(sig);
        const Spawned s = spawnSwept({"build", model, "-o", dir + "/out/", "-q"});
        ASSERT_TRUE(waitForTemporary(dir + "/out", 60.0));
        ::kill(s.pid, sig);
        const Ended e = waitFor(s);
        EXPECT_EQ(e.signal, sig) << "exit " << e.exitCode << ": " << e.err;
        EXPECT_TRUE(temporariesIn(dir + "/out").empty());
        EXPECT_EQ(readFile(dir + "/out/s1.obj").value_or(""), "old\n");
    }
}

TEST(Fault, AFullDiskLosesNoFileAndLeavesNoTemporary) {
    const std::string dir = makeTempDir();
    // Two small surfaces staged before a large one meets the limit.
    const std::string model = writeFile(dir, "m.swp",
                                        "circ small 8 0.5\ncirc large 300 0.5\ncirc path 300 2\n"
                                        "gcyl a small small\ngcyl b small small\ngcyl c large path\n");
    ASSERT_EQ(::mkdir((dir + "/out").c_str(), 0700), 0);
    for (const char* name : {"a.obj", "b.obj", "c.obj", "all.obj"}) writeFile(dir + "/out", name, "old\n");
    SpawnOptions options;
    options.fileSizeLimit = 1 << 20;
    for (const std::string& target : {dir + "/out/", dir + "/out/all.obj"}) {
        SCOPED_TRACE(target);
        const Ended e = runWith({"build", model, "-o", target, "-q"}, options);
        EXPECT_EQ(e.exitCode, 1) << e.err;
        EXPECT_TRUE(contains(e.err, "File too large")) << e.err;
        for (const auto& [name, bytes] : contentsOf(dir + "/out")) EXPECT_EQ(bytes, "old\n") << name;
    }
    // The demo's three files: the OBJ meets the limit after the SWP is staged.
    ASSERT_EQ(::mkdir((dir + "/demo").c_str(), 0700), 0);
    for (const char* name : {"swept-demo.obj", "swept-demo.swp", "swept-demo.png"})
        writeFile(dir + "/demo", name, "old\n");
    const Ended demo = runWith({"demo", "-o", dir + "/demo", "-q"}, options);
    EXPECT_EQ(demo.exitCode, 1) << demo.err;
    EXPECT_TRUE(contains(demo.err, "File too large")) << demo.err;
    for (const auto& [name, bytes] : contentsOf(dir + "/demo")) EXPECT_EQ(bytes, "old\n") << name;
}

TEST(Fault, AnUnwritableFolderIsAnErrorNamingTheReason) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", tori(1, 8));
    // Nothing can be created in /proc, whoever runs the test.
    const RunResult proc = runSwept({"build", model, "-o", "/proc/self/swept-test.obj"});
    EXPECT_EQ(proc.status, 1);
    EXPECT_TRUE(contains(proc.err, "swept-test.obj")) << proc.err;
    EXPECT_TRUE(contains(proc.err, "cannot create a file in its folder")) << proc.err;
    if (::geteuid() == 0) GTEST_SKIP() << "running as root: permission bits do not stop root's writes";
    ASSERT_EQ(::mkdir((dir + "/locked").c_str(), 0500), 0);
    const RunResult r = runSwept({"build", model, "-o", dir + "/locked/t.obj"});
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.err, "Permission denied")) << r.err;
    EXPECT_TRUE(entriesOf(dir + "/locked").empty());
}

}  // namespace
}  // namespace swept::test
