// --max-memory as users write it: the sizes it accepts, read by CLI11's
// size reader, and the message for one it does not.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "test_support.h"

namespace swept::test {
namespace {

// 8 x 24 samples: a few kilobytes of mesh, more than a budget of 1024 bytes.
const char* kVase =
    "bsp2 vase-profile 6 8\n"
    "[0 -1] [0 -1] [-0.8 -1] [-1 -0.5] [-0.4 0.3] [-0.7 1] [-0.7 1] [-0.7 1]\n"
    "srev vase 24 vase-profile\n";

std::string vaseModel() {
    const std::string path = makeTempDir() + "/vase.swp";
    std::ofstream(path, std::ios::binary) << kVase;
    return path;
}

TEST(MaxMemoryCli, EveryWayOfWritingOneKibibyte) {
    const std::string model = vaseModel();
    for (const char* size : {"1k", "1K", "1kb", "1KB", "1kib", "1KiB", "1024", "1024b", "1024B", "01k", "0001024"}) {
        SCOPED_TRACE(size);
        const RunResult r = runSwept({"check", model, "--max-memory", size});
        EXPECT_EQ(r.status, 1);
        EXPECT_NE(r.err.find("more than the memory budget of 1024 bytes (--max-memory)"), std::string::npos) << r.err;
    }
}

TEST(MaxMemoryCli, UnitsArePowersOf1024) {
    const std::string model = vaseModel();
    const RunResult r = runSwept({"check", model, "--max-memory", "2k"});
    EXPECT_NE(r.err.find("memory budget of 2048 bytes"), std::string::npos) << r.err;
    // The budget bounds the run's peak memory, the program's own included,
    // so it starts at tens of megabytes.
    for (const char* size : {"64m", "64M", "64mb", "1g", "2G", "1gib", "1t", "1TB", "1tib"}) {
        SCOPED_TRACE(size);
        const RunResult big = runSwept({"check", model, "--max-memory", size});
        EXPECT_EQ(big.status, 0) << big.err;
        EXPECT_NE(big.out.find("srev 'vase'"), std::string::npos) << big.out;
    }
}

TEST(MaxMemoryCli, WhatIsNoSizeIsAUsageError) {
    const std::string model = vaseModel();
    for (const char* size : {"lots", "k", "-1", "-1k", "+1k", "1.5k", "1x", "1kk", "0x400", "99999999999999999999",
                             "17179869184t", " 1k"}) {
        SCOPED_TRACE(size);
        const RunResult r = runSwept({"check", model, "--max-memory", size});
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err,
                  "swept: --max-memory: expected a size such as 512M or 4G, found '" + std::string(size) + "'\n");
        EXPECT_EQ(r.out, "");
    }
}

}  // namespace
}  // namespace swept::test
