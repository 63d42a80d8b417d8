// The comparisons the conformance suite makes of every backend against the CPU reference. The
// tolerances, the same for every backend: with FP32 depth storage |GPU - reference| <= 1/255 on at
// least 99.9 % of values and <= 4/255 everywhere; view depths within 2e-4 relative, with sky in
// exactly the same places. Each prints its figures.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "Reference/Reference.h"

namespace hbao::testing {

struct Figures {
    double worst = 0.0;
    double withinOne = 1.0;  // fraction of values within 1/255
    size_t count = 0;
};

inline Figures Compare(const std::vector<double>& gpu, const std::vector<double>& cpu) {
    Figures f;
    size_t within = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
        const double d = std::abs(gpu[i] - cpu[i]);
        f.worst = std::max(f.worst, std::isnan(d) ? 1.0 : d);
        within += d <= 1.0 / 255.0;
    }
    f.count = gpu.size();
    f.withinOne = gpu.empty() ? 1.0 : double(within) / double(gpu.size());
    return f;
}

inline void Report(const char* what, const Figures& f) {
    std::printf("    %-12s max |diff| %.6f (%.2f/255), within 1/255: %.4f%% of %zu\n", what,
                f.worst, f.worst * 255.0, 100.0 * f.withinOne, f.count);
}

inline void ExpectConforms(const char* what, const Figures& f) {
    Report(what, f);
    EXPECT_LE(f.worst, 4.0 / 255.0) << what;
    EXPECT_GE(f.withinOne, 0.999) << what;
}

// View depths: relative agreement, and sky in exactly the same places.
inline void ExpectSameDepths(const char* what, const std::vector<float>& gpu,
                             const std::vector<double>& cpu) {
    double worst = 0.0;
    size_t skyMismatch = 0;
    for (size_t i = 0; i < gpu.size() && i < cpu.size(); ++i) {
        const bool gpuSky = !(gpu[i] < 1e30f), cpuSky = reference::IsSky(cpu[i]);
        if (gpuSky != cpuSky) {
            ++skyMismatch;
            continue;
        }
        if (!cpuSky) worst = std::max(worst, std::abs(gpu[i] - cpu[i]) / cpu[i]);
    }
    std::printf("    %-12s max relative diff %.2e, sky mismatches %zu\n", what, worst, skyMismatch);
    EXPECT_EQ(skyMismatch, 0u) << what;
    EXPECT_LT(worst, 2e-4) << what;
}

}  // namespace hbao::testing
