// The differential check's default tolerance over every built-in model at every preset (about a
// second of evaluation, so the full tier; the quick tier checks the well-conditioned models at
// their typical presets in differential_test.cpp).
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "models/registry.h"
#include "validators/differential.h"
#include "validators/float_evaluated_test.h"
#include "validators/suite.h"

namespace shadecheck {
namespace {

// Float rounding is tolerated: the float instantiation of every built-in model, at every preset,
// against its own double instantiation. The margin is printed: the worst error/allowed ratio.
TEST(Differential, FloatInstantiationOfEveryBuiltinModelPasses) {
    DifferentialConfig config;
    config.comparePdf = false;  // the float view's pdf is the double one
    config.compareSampling = false;
    double worstRatio = 0.0;
    std::string worstModel;
    for (const auto& entry : builtinModels()) {
        std::vector<const Preset*> presets;
        for (const auto& p : entry.presets) presets.push_back(&p);
        ValidationResult r = compareWithReference(test::floatEvaluated(entry), presets, builtinReference(entry),
                                                  ParameterMap{}, config);
        EXPECT_EQ(r.verdict, Verdict::Pass) << summaryLine(r);
        for (const auto& m : r.measures)
            if (m.name == "eval worst error / allowed" && m.value > worstRatio) {
                worstRatio = m.value;
                worstModel = entry.info.name;
            }
    }
    std::cout << "worst float error / allowed over all built-in models: " << worstRatio << " (" << worstModel
              << ")\n";
    EXPECT_LT(worstRatio, 1.0);
}

}  // namespace
}  // namespace shadecheck
