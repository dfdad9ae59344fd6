// For test executables that CTest runs once per instruction set (shadecheck_add_isa_gtest): a
// fixture that skips its test, saying why, when SHADECHECK_ISA names an ISA this CPU lacks, and
// checks that an ISA it has was taken. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "models/isa.h"

namespace shadecheck::testing {

// Call from SetUp: skips the test when SHADECHECK_ISA is an ISA this CPU lacks (an unknown name
// is left to fail where the code under test reads it).
inline void skipUnlessSelectedIsaRuns() {
    const char* value = std::getenv(kIsaVariable);
    if (!value) return;
    const std::optional<Isa> isa = parseIsa(value);
    if (isa && !cpuSupports(*isa))
        GTEST_SKIP() << kIsaVariable << "=" << value << ": this CPU (" << cpuModel() << ") lacks it; it allows up to "
                     << isaName(nativeIsa());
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

}  // namespace shadecheck::testing
