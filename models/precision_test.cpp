#include "models/precision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "models/cook_torrance.h"
#include "models/lambert.h"
#include "models/registry.h"

namespace shadecheck {
namespace {

TEST(Precision, UnitRoundoffsNamesAndParsing) {
    EXPECT_EQ(unitRoundoff(DeclaredPrecision::Float64), 0x1p-53);
    EXPECT_EQ(unitRoundoff(DeclaredPrecision::Float32), 0x1p-24);
    EXPECT_EQ(unitRoundoff(DeclaredPrecision::Float16), 0x1p-11);
    for (DeclaredPrecision p : {DeclaredPrecision::Float64, DeclaredPrecision::Float32, DeclaredPrecision::Float16})
        EXPECT_EQ(parseDeclaredPrecision(toString(p)), p);
    EXPECT_FALSE(parseDeclaredPrecision("double"));
    EXPECT_FALSE(parseDeclaredPrecision(""));
    static_assert(precisionOf<float>() == DeclaredPrecision::Float32);
    static_assert(precisionOf<double>() == DeclaredPrecision::Float64);
    static_assert(precisionOf<long double>() == DeclaredPrecision::Float64);
}

// judgedAt(float32) evaluates the float instantiation, on inputs rounded to float, for eval, pdf
// and sample alike; float64 stays the double one.
TEST(Precision, AFloat32HandleEvaluatesTheFloatInstantiation) {
    const ModelEntry* entry = findModel("cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_NE(entry, nullptr);
    const ParameterSet& values = entry->presets.front().values;
    const ModelHandle asDouble = entry->create(values);
    const ModelHandle asFloat = asDouble.judgedAt(DeclaredPrecision::Float32);
    EXPECT_EQ(asDouble.precision(), DeclaredPrecision::Float64);
    EXPECT_EQ(asFloat.precision(), DeclaredPrecision::Float32);
    const auto single = CookTorranceGgxSmithCorrelatedSchlick<float>::fromParameters(values);
    const Vec3<double> wi = normalize(Vec3<double>{0.3, -0.2, 0.8}), wo = normalize(Vec3<double>{-0.1, 0.4, 0.7});
    const Rgb<float> expected = single.eval(vecCast<float>(wi), vecCast<float>(wo));
    const Rgb<double> got = asFloat.eval(wi, wo);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(got[c], static_cast<double>(expected[c]));
    EXPECT_EQ(asFloat.pdf(wi, wo), static_cast<double>(single.pdf(vecCast<float>(wi), vecCast<float>(wo))));
    EXPECT_NE(asFloat.eval(wi, wo).r, asDouble.eval(wi, wo).r) << "float rounding shows at a generic input";
    const auto sample = asFloat.sample(wo, {0.3, 0.7}, 0.0);
    ASSERT_TRUE(sample.has_value());
    EXPECT_NEAR(length(sample->wi), 1.0, 64.0 * 0x1p-24);
    // A random number just below 1 stays below 1 in float (1 - 2^-53 would round to 1).
    const auto edge = asFloat.sample(wo, {0.5, 1.0 - 0x1p-53}, 1.0 - 0x1p-53);
    ASSERT_TRUE(edge.has_value());
    EXPECT_TRUE(std::isfinite(edge->weight.r) && std::isfinite(edge->pdf));
}

// judgedAt(float16) evaluates the binary16 instantiation where one is built, and is refused, naming
// the model, where none is.
TEST(Precision, AFloat16HandleEvaluatesTheHalfInstantiation) {
    const ModelEntry* entry = findModel("cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_NE(entry, nullptr);
    ASSERT_TRUE(entry->float16Built);
    const ParameterSet& values = entry->presets.front().values;
    const ModelHandle asHalf = entry->create(values).judgedAt(DeclaredPrecision::Float16);
    EXPECT_EQ(asHalf.precision(), DeclaredPrecision::Float16);
    const auto half = CookTorranceGgxSmithCorrelatedSchlick<Half>::fromParameters(values);
    const Vec3<double> wi = normalize(Vec3<double>{0.3, -0.2, 0.8}), wo = normalize(Vec3<double>{-0.1, 0.4, 0.7});
    const Rgb<Half> expected = half.eval(vecCast<Half>(wi), vecCast<Half>(wo));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(asHalf.eval(wi, wo)[c], static_cast<double>(expected[c]));
    const double exact = entry->create(values).eval(wi, wo).r;
    EXPECT_NE(asHalf.eval(wi, wo).r, exact);
    EXPECT_NEAR(asHalf.eval(wi, wo).r, exact, 32.0 * 0x1p-11 * exact) << "half rounding, not a different formula";
    const auto edge = asHalf.sample(wo, {0.5, 1.0 - 0x1p-53}, 1.0 - 0x1p-53);
    ASSERT_TRUE(edge.has_value()) << "a random number just below 1 stays below 1 in half";
    EXPECT_NEAR(length(edge->wi), 1.0, 64.0 * 0x1p-11);

    const ModelEntry* ward = findModel("ward");
    ASSERT_NE(ward, nullptr);
    EXPECT_FALSE(ward->float16Built);
    try {
        (void)ward->create(ward->presets.front().values).judgedAt(DeclaredPrecision::Float16);
        ADD_FAILURE() << "ward has no float16 instantiation";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'ward'"), std::string::npos) << e.what();
    }
}

// A C++ model registered for the scalar type it ships in is judged at that type's precision.
TEST(Precision, AnEntryTakesItsPrecisionFromItsScalarType) {
    const ModelEntry asDouble = makeEntry<Lambert>(), asFloat = makeEntry<Lambert, float>();
    EXPECT_EQ(asDouble.precision, DeclaredPrecision::Float64);
    EXPECT_EQ(asFloat.precision, DeclaredPrecision::Float32);
    const ParameterSet& values = asFloat.presets.front().values;
    EXPECT_EQ(asDouble.create(values).precision(), DeclaredPrecision::Float64);
    const ModelHandle handle = asFloat.create(values);
    EXPECT_EQ(handle.precision(), DeclaredPrecision::Float32);
    const Vec3<double> wi = normalize(Vec3<double>{0.3, -0.2, 0.8}), wo = normalize(Vec3<double>{-0.1, 0.4, 0.7});
    const Rgb<float> expected = Lambert<float>::fromParameters(values).eval(vecCast<float>(wi), vecCast<float>(wo));
    EXPECT_EQ(handle.eval(wi, wo).r, static_cast<double>(expected.r));
}

}  // namespace
}  // namespace shadecheck
