// libFuzzer target: the SVG reader (readSvg, swept/io/svg_read.h), with arcs
// exact and as cubics.
//
// Oracle: every diagnostic names the file and a line and column inside the
// text (one past the end of a line allowed); every figure path has pieces,
// breaks 0, 1, ..., n, and pieces that meet exactly where their numbers are
// finite (each piece starts at the point the previous one ended, through the
// same affine map). An exception escaping the reader, which documents none,
// is reported by libFuzzer as a crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model_pipeline.h"
#include "swept/io/svg_read.h"

namespace {

constexpr std::string_view kFileName = "fuzz.svg";

bool finite(const swept::Point3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::vector<std::string> readOnly(std::string_view text) {
    std::vector<std::string> problems;
    std::vector<std::size_t> lineLengths{0};
    for (const char c : text) {
        if (c == '\n')
            lineLengths.push_back(0);
        else
            ++lineLengths.back();
    }
    for (const bool cubics : {false, true}) {
        swept::SvgReadOptions options;
        options.arcsAsCubics = cubics;
        const swept::SvgRead r = swept::readSvg(text, kFileName, options);
        for (const auto* list : {&r.errors, &r.warnings})
            for (const swept::Diagnostic& d : *list) {
                const bool inside = d.loc.line >= 1 && static_cast<std::size_t>(d.loc.line) <= lineLengths.size() &&
                                    d.loc.column >= 1 &&
                                    static_cast<std::size_t>(d.loc.column) <= lineLengths[d.loc.line - 1] + 1;
                if (d.file != kFileName || !inside) problems.push_back("misplaced: " + formatDiagnostic(d));
            }
        for (const swept::Figure& f : r.figures)
            for (const swept::FigurePath& p : f.paths) {
                const std::vector<swept::BezierPiece>& pieces = p.chain.pieces;
                if (pieces.empty()) problems.push_back("a figure path of '" + f.name + "' without pieces");
                if (p.chain.breaks.size() != pieces.size() + 1) problems.push_back("breaks and pieces disagree");
                for (std::size_t k = 0; k < p.chain.breaks.size(); ++k)
                    if (p.chain.breaks[k] != static_cast<double>(k)) problems.push_back("breaks are not 0, 1, ...");
                for (std::size_t k = 1; k < pieces.size(); ++k) {
                    const swept::Point3 &a = pieces[k - 1].cp.back(), &b = pieces[k].cp.front();
                    if (finite(a) && finite(b) && a != b) problems.push_back("pieces of '" + f.name + "' do not meet");
                }
            }
    }
    return problems;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return swept::fuzz::fuzzOneInput("fuzz_svg_read", data, size, readOnly);
}
