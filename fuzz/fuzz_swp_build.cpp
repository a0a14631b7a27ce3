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
#include <string>
#include <string_view>
#include <vector>

#include "model_pipeline.h"

namespace {

std::vector<std::string> wholeWay(std::string_view text) { return swept::fuzz::runPipeline(text).problems; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return swept::fuzz::fuzzOneInput("fuzz_swp_build", data, size, wholeWay);
}
