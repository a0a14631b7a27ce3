// libFuzzer target: the SWP parser alone (parseSwp, swept/scene/swp_parse.h).
//
// Oracle: the parser's promises (checkParse in model_pipeline.h): errors
// exactly when there is no model, every diagnostic at a place inside the
// text, the error cap, and a model that reads back the same after
// formatSwp. A broken promise stops the run with a trap; an exception
// escaping the parser, which documents none, is reported by libFuzzer as a
// crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model_pipeline.h"

namespace {

std::vector<std::string> parseOnly(std::string_view text) {
    std::vector<std::string> problems;
    swept::fuzz::checkParse(text, swept::parseSwp(text, swept::fuzz::kModelName), problems);
    return problems;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return swept::fuzz::fuzzOneInput("fuzz_swp_parse", data, size, parseOnly);
}
