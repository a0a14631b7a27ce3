// Helpers shared by the benchmark programs: the workload data files,
// wall-clock timing of repeated runs, and profile samples taken from a
// B-spline's exact derivatives.
#pragma once

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "swept/curve/bspline.h"
#include "swept/sampling/uniform_sampling.h"

namespace swept::bench {

/// SplitMix64 (Steele, Lea, Flood 2014), the generator of the workload data
/// (../shared/bench/data/gen_data.py: u = (z >> 11) 2^-53).
struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// A double in [0, 1) from the top 53 bits.
    double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
    /// Uniform in [a, b).
    double uniform(double a, double b) { return a + (b - a) * unit(); }
};

using Clock = std::chrono::steady_clock;

/// The rows of a workload data file: `#` comment lines, one line with the row
/// count, then `cols` whitespace-separated decimals per row, read with strtod,
/// row after row in one array; nullopt, and `error` says why, when the file
/// cannot be read or does not hold that.
inline std::optional<std::vector<double>> readTable(const std::string& path, std::size_t cols, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = "cannot open " + path + " (set SWEPT_BENCH_DATA to the bench/data folder)";
        return std::nullopt;
    }
    std::string line;
    long rows = -1;
    std::vector<double> values;
    while (std::getline(in, line)) {
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const char* p = line.c_str();
        char* end = nullptr;
        if (rows < 0) {
            rows = std::strtol(p, &end, 10);
            if (end == p || rows <= 0) {
                error = path + ": expected the row count, found '" + line + "'";
                return std::nullopt;
            }
            continue;
        }
        for (std::size_t c = 0; c < cols; ++c) {
            errno = 0;
            const double v = std::strtod(p, &end);
            if (end == p || errno == ERANGE) {
                error = path + ": expected " + std::to_string(cols) + " numbers in '" + line + "'";
                return std::nullopt;
            }
            values.push_back(v);
            p = end;
        }
    }
    if (rows < 0 || values.size() != static_cast<std::size_t>(rows) * cols) {
        error = path + ": expected " + std::to_string(rows) + " rows of " + std::to_string(cols) + " numbers, found " +
                std::to_string(values.size()) + " numbers";
        return std::nullopt;
    }
    return values;
}

/// Wall times of the three repetitions and their median.
struct Timing {
    std::array<double, 3> seconds{};
    [[nodiscard]] double median() const {
        std::array<double, 3> s = seconds;
        std::sort(s.begin(), s.end());
        return s[1];
    }
};

inline double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The sample of a B-spline at u from its exact first and second
/// derivatives, with the direction of travel as its tangent both ways
/// (`zero`: the length below which a derivative counts as vanishing; +x
/// where no derivative gives a direction).
inline CurveSample exactSample(const BSpline& curve, double u, double zero) {
    const Jet d = evalWithDerivatives(curve, u);
    CurveSample s;
    s.u = u;
    s.position = d.position;
    s.d1 = d.d1;
    s.d2 = d.d2;
    s.tangent = s.tangentIn = travelDirection(d.d1, d.d2, Vec3{0.0}, false, zero).value_or(Vec3{1.0, 0.0, 0.0});
    return s;
}

}  // namespace swept::bench
