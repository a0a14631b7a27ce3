// One file of tests/regressions/ through the fuzz targets' pipeline
// (fuzz/model_pipeline.h), checked against what its header expects:
//
//   # Expect: error     the model is refused with located errors
//   # Expect: finite    the model is accepted, built, written (to memory),
//                       and every number of every output is finite
//   # Expect: error or finite
//                       either, where both are right (a number range may
//                       refuse the model, or scale-invariant code build it)
//   # Pending: WHY      the fix is not in yet: the expectation must FAIL
//                       (and the test says when it starts to hold, so the
//                       line can go)
//
// Any broken promise of the pipeline, an exception, or a run past the time
// limit (a hang) fails the expectation. Usage: run_regression FILE.
#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "model_pipeline.h"

namespace {

/// Seconds a file may take before it counts as a hang (the sanitizer build
/// included; the files are small).
constexpr unsigned kTimeLimitSeconds = 20;

const char* gFile = "";
bool gPending = false;

/// A hang: the expectation fails. Only async-signal-safe calls here.
extern "C" void onAlarm(int) {
    const char* what = gPending ? ": still hangs (Pending)\n" : ": FAIL: a hang, no result within the time limit\n";
    (void)!write(2, gFile, std::strlen(gFile));
    (void)!write(2, what, std::strlen(what));
    _exit(gPending ? 0 : 1);
}

/// The value of the header line `# KEY: value`, or "" if there is none.
std::string headerValue(const std::string& text, const std::string& key) {
    std::istringstream lines(text);
    const std::string prefix = "# " + key + ":";
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(prefix, 0) != 0) continue;
        std::string value = line.substr(prefix.size());
        value.erase(0, value.find_first_not_of(" \t"));
        value.erase(value.find_last_not_of(" \t\r") + 1);
        return value;
    }
    return "";
}

/// Why the expectation fails, or "" when it holds; the errors of a refused
/// model are appended to `errors`.
std::string judge(const std::string& text, const std::string& expect, std::string& errors) {
    swept::fuzz::PipelineReport report;
    try {
        report = swept::fuzz::runPipeline(text);
    } catch (const std::exception& e) {
        return std::string("an exception escaped: ") + e.what();
    }
    for (const swept::Diagnostic& d : report.errors) errors += "\n  " + swept::formatDiagnostic(d);
    std::string why;
    for (const std::string& p : report.problems) why += "\n  " + p;
    if (!why.empty()) return "broken promises:" + why;
    if (expect == "error" && report.accepted) return "the model was accepted, an error was expected";
    if (expect == "finite" && !report.accepted) return "the model was refused, finite output was expected:" + errors;
    if (report.accepted && report.overTotalBudget) return "the model is over the pipeline's budget: not built";
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: run_regression FILE.swp\n";
        return 2;
    }
    gFile = argv[1];
    std::ifstream in(gFile, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (!in) {
        std::cerr << gFile << ": cannot read\n";
        return 2;
    }
    const std::string text = buffer.str();
    const std::string expect = headerValue(text, "Expect");
    if (expect != "error" && expect != "finite" && expect != "error or finite") {
        std::cerr << gFile << ": the header needs a line '# Expect: error', '# Expect: finite' or "
                  << "'# Expect: error or finite'\n";
        return 2;
    }
    const std::string pending = headerValue(text, "Pending");
    gPending = !pending.empty();

    std::signal(SIGALRM, onAlarm);
    alarm(kTimeLimitSeconds);
    std::string errors;
    const std::string why = judge(text, expect, errors);
    alarm(0);
    if (gPending) {
        if (why.empty()) {
            std::cerr << gFile << ": FAIL: now gives the expected outcome (" << expect
                      << "): the fix is in, remove the line '# Pending: " << pending << "'\n";
            return 1;
        }
        std::cout << gFile << ": still fails, as its Pending line says (" << pending << "): " << why << '\n';
        return 0;
    }
    if (!why.empty()) {
        std::cerr << gFile << ": FAIL: " << why << '\n';
        return 1;
    }
    std::cout << gFile << ": ok (" << expect << ")" << errors << '\n';
    return 0;
}
