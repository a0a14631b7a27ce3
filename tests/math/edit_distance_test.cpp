// The edit distance against its definition, computed by plain recursion
// over the last letters, on random short words of a small alphabet.
#include "swept/math/edit_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "test_support.h"

namespace swept {
namespace {

/// Optimal string alignment by its recurrence, without a table: the last
/// letters are deleted, inserted, substituted or (equal crosswise) swapped.
std::size_t byDefinition(const std::string& a, const std::string& b) {
    if (a.empty()) return b.size();
    if (b.empty()) return a.size();
    const std::string a1 = a.substr(0, a.size() - 1), b1 = b.substr(0, b.size() - 1);
    std::size_t d = std::min(
        {byDefinition(a1, b) + 1, byDefinition(a, b1) + 1, byDefinition(a1, b1) + (a.back() == b.back() ? 0 : 1)});
    if (a.size() > 1 && b.size() > 1 && a.back() == b[b.size() - 2] && a[a.size() - 2] == b.back())
        d = std::min(d, byDefinition(a.substr(0, a.size() - 2), b.substr(0, b.size() - 2)) + 1);
    return d;
}

TEST(EditDistance, IsItsDefinitionOnRandomWords) {
    test::Rng rng(4101);
    for (int i = 0; i < 400; ++i) {
        std::string a, b;
        const int na = rng.integer(0, 6), nb = rng.integer(0, 6);
        for (int k = 0; k < na; ++k) a += static_cast<char>('a' + rng.integer(0, 2));
        for (int k = 0; k < nb; ++k) b += static_cast<char>('a' + rng.integer(0, 2));
        EXPECT_EQ(editDistance(a, b), byDefinition(a, b)) << a << " / " << b;
        EXPECT_EQ(editDistance(a, b), editDistance(b, a)) << a << " / " << b;
    }
}

TEST(EditDistance, CountsASwapOfNeighboursAsOne) {
    EXPECT_EQ(editDistance("bulid", "build"), 1u);
    EXPECT_EQ(editDistance("build", "build"), 0u);
    EXPECT_EQ(editDistance("", "svg"), 3u);
    EXPECT_EQ(editDistance("sample", "simple"), 1u);
    EXPECT_EQ(editDistance("ca", "abc"), 3u);  // no letter is edited twice
}

}  // namespace
}  // namespace swept
