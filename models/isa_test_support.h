// Fixtures for tests under several instruction sets: run by CTest once per ISA with SHADECHECK_ISA
// set (shadecheck_add_gtest EVERY_ISA), or parameterised by the ISA in one run. Either way a test
// for an ISA this CPU lacks is skipped, saying why. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "models/isa.h"

namespace shadecheck::testing {

// Call from SetUp: skips the test when this CPU lacks `isa`; `what` names where it was asked for.
inline void skipUnlessCpuSupports(Isa isa, const std::string& what) {
    if (!cpuSupports(isa))
        GTEST_SKIP() << what << ": this CPU (" << cpuModel() << ") lacks it; it allows up to " << isaName(nativeIsa());
}

// Call from SetUp: skips the test when SHADECHECK_ISA is an ISA this CPU lacks (an unknown name
// is left to fail where the code under test reads it).
inline void skipUnlessSelectedIsaRuns() {
    const char* value = std::getenv(kIsaVariable);
    if (!value) return;
    if (const std::optional<Isa> isa = parseIsa(value)) skipUnlessCpuSupports(*isa, std::string(kIsaVariable) + "=" + value);
}

class UnderSelectedIsa : public ::testing::Test {
protected:
    void SetUp() override { skipUnlessSelectedIsaRuns(); }
};

template <typename Param>
class UnderSelectedIsaWithParam : public ::testing::TestWithParam<Param> {
protected:
    void SetUp() override { skipUnlessSelectedIsaRuns(); }
};

// A test parameterised by the ISA (INSTANTIATE_TEST_SUITE_P(..., ValuesIn(isas), isaTestName)).
class OnEachIsa : public ::testing::TestWithParam<Isa> {
protected:
    void SetUp() override { skipUnlessCpuSupports(GetParam(), std::string(isaName(GetParam()))); }
};

// "sse42" for sse4.2: a test name takes letters and digits only.
inline std::string isaTestName(const ::testing::TestParamInfo<Isa>& info) {
    std::string name(isaName(info.param));
    std::erase(name, '.');
    return name;
}

}  // namespace shadecheck::testing
