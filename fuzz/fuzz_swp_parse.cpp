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
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "model_pipeline.h"

namespace {

/// Inputs beyond this many bytes are skipped: they find nothing a small
/// one does not, only more slowly.
constexpr std::size_t kMaxInput = 4096;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > kMaxInput) return -1;  // not added to the corpus
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const swept::ParseResult parsed = swept::parseSwp(text, swept::fuzz::kModelName);
    std::vector<std::string> problems;
    swept::fuzz::checkParse(text, parsed, problems);
    if (!problems.empty()) {
        for (const std::string& p : problems) std::fprintf(stderr, "fuzz_swp_parse: %s\n", p.c_str());
        __builtin_trap();
    }
    return 0;
}
