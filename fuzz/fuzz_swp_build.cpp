// libFuzzer target: a model through everything the command line does with
// it (runPipeline in model_pipeline.h): parse, the memory budget, the
// measures of `swept info`, samples and frames, every surface built with
// buildSurface<float>, checked and written as OBJ, the 2D curves as SVG;
// all in memory, with small budgets.
//
// NaN oracle: a model that parsed without error must give finite numbers in
// every output, or be refused with an error; any other broken promise of
// the pipeline traps too. Exceptions are not caught (the library documents
// none), so libFuzzer reports one escaping as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "model_pipeline.h"

namespace {

/// Inputs beyond this many bytes are skipped (see fuzz_swp_parse.cpp).
constexpr std::size_t kMaxInput = 4096;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > kMaxInput) return -1;  // not added to the corpus
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const swept::fuzz::PipelineReport report = swept::fuzz::runPipeline(text);
    if (!report.problems.empty()) {
        for (const std::string& p : report.problems) std::fprintf(stderr, "fuzz_swp_build: %s\n", p.c_str());
        __builtin_trap();
    }
    return 0;
}
