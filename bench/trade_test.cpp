// The trade runner: the Pareto front on constructed sets, and a quick run whose JSON has every
// axis with at least two variants, errors that are plausible, and a front that is consistent.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "bench/trade.h"
#include "bench/trade_json.h"
#include "report/trade_document.h"

namespace shadecheck::trade {
namespace {

TradeAxis axisOf(std::vector<std::pair<double, double>> errorTime) {
    TradeAxis axis;
    for (std::size_t k = 0; k < errorTime.size(); ++k) {
        TradeVariant v;
        v.name = std::string("v").append(std::to_string(k));
        v.error = errorTime[k].first;
        v.timeNs = errorTime[k].second;
        axis.variants.push_back(v);
    }
    paretoFront(axis);
    return axis;
}

std::vector<bool> front(const TradeAxis& axis) {
    std::vector<bool> f;
    for (const auto& v : axis.variants) f.push_back(v.onFront);
    return f;
}

TEST(Pareto, KeepsExactlyTheVariantsNoOtherBeatsInBothErrorAndTime) {
    // v0 exact and slow, v1 fast and rough, v2 in between (on the front), v3 worse than v2 in both,
    // v4 as accurate as v0 but slower (dominated by v0), v5 as fast as v1 but less accurate.
    TradeAxis axis = axisOf({{0.0, 10.0}, {0.1, 1.0}, {0.01, 3.0}, {0.02, 4.0}, {0.0, 12.0}, {0.2, 1.0}});
    EXPECT_EQ(front(axis), (std::vector<bool>{true, true, true, false, false, false}));
    EXPECT_EQ(axis.variants[3].dominatedBy, "v2");
    EXPECT_EQ(axis.variants[4].dominatedBy, "v0");
    EXPECT_EQ(axis.variants[5].dominatedBy, "v1");
}

TEST(Pareto, NamesTheFastestDominatingVariantAndKeepsTies) {
    // v2 is dominated by v0 and v1; v1 is the faster. v3 equals v1 exactly: neither dominates.
    TradeAxis axis = axisOf({{0.001, 2.0}, {0.001, 1.0}, {0.01, 5.0}, {0.001, 1.0}});
    EXPECT_EQ(front(axis), (std::vector<bool>{false, true, false, true}));
    EXPECT_EQ(axis.variants[0].dominatedBy, "v1");
    EXPECT_EQ(axis.variants[2].dominatedBy, "v1");
}

TEST(Pareto, ANotANumberErrorIsDominatedByAnyFiniteVariantNoSlower) {
    TradeAxis axis = axisOf({{std::nan(""), 1.0}, {0.5, 1.0}, {std::nan(""), 0.5}});
    EXPECT_EQ(front(axis), (std::vector<bool>{false, true, true}));
    EXPECT_EQ(axis.variants[0].dominatedBy, "v1");
}

class QuickTradeRun : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        TradeOptions options;
        options.size = TradeSize::Quick;
        options.references = SHADECHECK_REFERENCES_DIR;
        run_ = new TradeRun(runTrade(options));
    }
    static void TearDownTestSuite() { delete run_; }
    static const TradeAxis& axis(const std::string& name) {
        for (const auto& a : run_->axes)
            if (a.name == name) return a;
        throw std::runtime_error("no axis " + name);
    }
    static const TradeVariant& variant(const std::string& axisName, const std::string& name) {
        for (const auto& v : axis(axisName).variants)
            if (v.name == name) return v;
        throw std::runtime_error("no variant " + name + " in " + axisName);
    }
    static void checkHasEveryAxisWithTwoOrMoreTimedVariantsAndAFront();
    static void checkExactVariantsAreRoundingAndApproximationsAreWorse();
    static void checkRenderPathsAgreeExactlyAndConstantHCostsError();
    static void checkMonteCarloErrorFallsWithTheSampleCount();
    static void checkFinerTablesAndHigherOrdersAreMoreAccurate();
    static void checkJsonCarriesTheFrontAndPassesTheReportsCheck();
    static TradeRun* run_;
};
TradeRun* QuickTradeRun::run_ = nullptr;

void QuickTradeRun::checkHasEveryAxisWithTwoOrMoreTimedVariantsAndAFront() {
    std::vector<std::string> names;
    for (const auto& a : run_->axes) names.push_back(a.name);
    EXPECT_EQ(names, (std::vector<std::string>{"fresnel-gold", "fresnel-glass", "fresnel-inside-glass",
                                               "blinn-phong-normalization", "pow", "precision", "simd", "render-path",
                                               "render-path-spheres", "albedo-samples", "furnace-samples", "table-plain",
                                               "table-merl", "sh-order"}));
    for (const auto& a : run_->axes) {
        EXPECT_GE(a.variants.size(), 2u) << a.name;
        int onFront = 0;
        for (const auto& v : a.variants) {
            EXPECT_GT(v.timeNs, 0.0) << a.name << " / " << v.name;
            EXPECT_TRUE(std::isfinite(v.error)) << a.name << " / " << v.name;
            onFront += v.onFront ? 1 : 0;
        }
        EXPECT_GE(onFront, 1) << a.name;
    }
}

// The exact formulas in float against long double: rounding only. A few operations, each within
// half an ulp, give a few ulps; 64 ulps (4e-6 relative) leaves room for the sqrt/division chains
// of GGX's Λ at grazing angles and is still far below any approximation (Schlick's error is
// percent-level, a polynomial pow's 1e-4 and up).
constexpr double kRoundingUlps = 64.0;
// x^ke multiplies the relative error of x by ke: cosθH = sum.z/|sum| carries about 3 ulps (the
// sum, the sqrt of three squares, the division), so 32·3 plus the kRoundingUlps of the rest.
constexpr double kPowRoundingUlps = 32.0 * 3.0 + kRoundingUlps;

void QuickTradeRun::checkExactVariantsAreRoundingAndApproximationsAreWorse() {
    for (const auto& [axisName, exact, approximate] :
         {std::tuple{"fresnel-gold", "exact conductor", "schlick"}, std::tuple{"fresnel-glass", "exact dielectric", "schlick"},
          std::tuple{"blinn-phong-normalization", "exact", "(ke+8)/(8pi)"}, std::tuple{"pow", "std::pow", "polypow24"}}) {
        const TradeVariant& e = variant(axisName, exact);
        const TradeVariant& a = variant(axisName, approximate);
        ASSERT_TRUE(e.errorUlps.has_value());
        EXPECT_LE(*e.errorUlps, std::string(axisName) == "pow" ? kPowRoundingUlps : kRoundingUlps)
            << axisName << ": " << e.worstCase;
        EXPECT_GT(a.error, 10.0 * e.error) << axisName;
    }
    // Inside glass the exact Fresnel's slope is infinite at the critical angle (cosθt = √(1 −
    // sin²θi/η²) → 0), so float's rounding of the inputs (u = 6e-8) moves F by up to about √u =
    // 2.4e-4 there, not a few ulps. Just past the critical angle F = 1, and Schlick at cosθi gives
    // at most f0 + (1 − f0)(1 − cos 41.8°)⁵ = 0.041: an error of at least 0.95, where Schlick at
    // the transmitted cosine is exact; elsewhere it keeps Schlick's own error.
    EXPECT_LE(variant("fresnel-inside-glass", "exact dielectric").error, std::sqrt(0x1p-24));
    EXPECT_GE(variant("fresnel-inside-glass", "schlick at cos theta_i").error, 0.95);
    EXPECT_LT(variant("fresnel-inside-glass", "schlick at cos theta_t").error,
              0.5 * variant("fresnel-inside-glass", "schlick at cos theta_i").error);
    // Higher polynomial degree, smaller error.
    EXPECT_LT(variant("pow", "polypow35").error, variant("pow", "polypow24").error);
    EXPECT_LT(variant("pow", "polypow47").error, variant("pow", "polypow35").error);
    // Precision: the reference has no error; double is below float's rounding, which is at most kRoundingUlps.
    EXPECT_EQ(variant("precision", "long double").error, 0.0);
    EXPECT_LT(variant("precision", "double").error, variant("precision", "float").error);
    EXPECT_LE(*variant("precision", "float").errorUlps, kRoundingUlps);
    EXPECT_LT(*variant("precision", "double").errorUlps, 1.0);
}

void QuickTradeRun::checkRenderPathsAgreeExactlyAndConstantHCostsError() {
    for (const char* a : {"render-path", "render-path-spheres"}) {
        EXPECT_EQ(variant(a, "general").error, 0.0);
        EXPECT_EQ(variant(a, "specialised").error, 0.0) << "the specialised path gives the same image";
        // Both scenes have a `specular` highlight under a point light and a perspective camera.
        EXPECT_GT(*variant(a, "specialised, constant H").maxError, 1e-3) << a;
    }
}

void QuickTradeRun::checkMonteCarloErrorFallsWithTheSampleCount() {
    // 256 → 65536 samples: 1/sqrt(N) predicts a 16x smaller error; with 4 seeds the RMS is itself
    // uncertain by about 1/sqrt(2·4) = 35%, so a factor 4 is a safe lower bound.
    const TradeAxis& albedo = axis("albedo-samples");
    EXPECT_LT(4.0 * albedo.variants.back().error, albedo.variants.front().error);
    EXPECT_GT(albedo.variants.back().timeNs, albedo.variants.front().timeNs);
}

void QuickTradeRun::checkFinerTablesAndHigherOrdersAreMoreAccurate() {
    EXPECT_LT(variant("table-plain", "7 theta nodes, multilinear").error, variant("table-plain", "4 theta nodes, multilinear").error);
    EXPECT_LT(variant("table-merl", "24x24x48, multilinear").error, variant("table-merl", "12x12x24, multilinear").error);
    const TradeAxis& sh = axis("sh-order");
    EXPECT_LT(sh.variants.back().error, sh.variants.front().error);
}

void QuickTradeRun::checkJsonCarriesTheFrontAndPassesTheReportsCheck() {
    const std::string text = toJsonText(*run_);
    EXPECT_NO_THROW(checkTradeDocument(text, "quick-run.json"));
    nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["schema"], "shadecheck-trade");
    ASSERT_EQ(j["axes"].size(), run_->axes.size());
    for (std::size_t k = 0; k < run_->axes.size(); ++k) {
        const auto& a = j["axes"][k];
        std::size_t onFront = 0;
        for (const auto& v : a["variants"]) {
            onFront += v["onFront"].get<bool>() ? 1 : 0;
            EXPECT_EQ(v["onFront"].get<bool>(), v["dominatedBy"].is_null()) << a["name"];
        }
        EXPECT_EQ(a["front"].size(), onFront) << a["name"];
    }
}

// One test, so the quick run (about 3 s) is measured once and not once per CTest entry.
TEST_F(QuickTradeRun, MeasuresEveryAxisPlausibly) {
    {
        SCOPED_TRACE("HasEveryAxisWithTwoOrMoreTimedVariantsAndAFront");
        checkHasEveryAxisWithTwoOrMoreTimedVariantsAndAFront();
    }
    {
        SCOPED_TRACE("ExactVariantsAreRoundingAndApproximationsAreWorse");
        checkExactVariantsAreRoundingAndApproximationsAreWorse();
    }
    {
        SCOPED_TRACE("RenderPathsAgreeExactlyAndConstantHCostsError");
        checkRenderPathsAgreeExactlyAndConstantHCostsError();
    }
    {
        SCOPED_TRACE("MonteCarloErrorFallsWithTheSampleCount");
        checkMonteCarloErrorFallsWithTheSampleCount();
    }
    {
        SCOPED_TRACE("FinerTablesAndHigherOrdersAreMoreAccurate");
        checkFinerTablesAndHigherOrdersAreMoreAccurate();
    }
    {
        SCOPED_TRACE("JsonCarriesTheFrontAndPassesTheReportsCheck");
        checkJsonCarriesTheFrontAndPassesTheReportsCheck();
    }
}

}  // namespace
}  // namespace shadecheck::trade
