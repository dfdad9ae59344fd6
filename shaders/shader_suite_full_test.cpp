// Every validator on the example GGX shader, on lavapipe, at float32: about 8 s on 2 cores (the
// validators evaluate in batches, one dispatch each), kept in the full tier to hold the quick one
// short; cli/shader_cli_test.cpp runs reciprocity at every preset in the quick tier.
#include <gtest/gtest.h>

#include "shaders/shader_model.h"
#include "validators/suite.h"

namespace shadecheck::shaders {
namespace {

const std::filesystem::path kExamples = SHADER_EXAMPLES_DIR;

const Claims kGgxClaims{.reciprocal = true, .energyConserving = true, .isotropic = true, .hasDeltaLobe = false};

// Every validator, at float32, on the example at each of its presets: no FAIL or ERROR.
TEST(ShaderModel, TheExampleGgxPassesEveryValidator) {
    const std::vector<ModelEntry> models = {
        brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims, kDefaultVulkanDevice)};
    int results = 0;
    for (const SuiteCase& c : enumerateCases(models)) {
        const ValidationResult r = runCase(c, Tier::Quick);
        ++results;
        EXPECT_TRUE(r.verdict == Verdict::Pass || r.verdict == Verdict::ExpectedFailure) << c.name() << ": " << r.message;
    }
    EXPECT_GT(results, 20);
}

}  // namespace
}  // namespace shadecheck::shaders
