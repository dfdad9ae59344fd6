// The differential check against a reference model: the parameter map's language and errors,
// the default tolerance (float instantiations of well-conditioned models pass against their
// double selves; every built-in model in differential_full_test.cpp), and wrong-but-valid variants that every property validator passes and the
// differential check fails, at the place where they differ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "models/cook_torrance.h"
#include "models/oren_nayar.h"
#include "models/registry.h"
#include "validators/differential.h"
#include "validators/float_evaluated_test.h"
#include "validators/pinned_values.h"
#include "validators/relative_error.h"
#include "validators/suite.h"

namespace shadecheck {
namespace {

using test::floatEvaluated;

std::vector<const Preset*> allPresets(const ModelEntry& entry) {
    std::vector<const Preset*> out;
    for (const auto& p : entry.presets) out.push_back(&p);
    return out;
}

const ModelEntry& builtin(std::string_view name) {
    const ModelEntry* entry = findModel(name);
    if (!entry) throw std::runtime_error("no built-in model " + std::string(name));
    return *entry;
}

ValidationResult compare(const ModelEntry& candidate, std::string_view reference, std::string_view map = "",
                         DifferentialConfig config = {}) {
    return compareWithReference(candidate, allPresets(candidate), builtinReference(builtin(reference)),
                                map.empty() ? ParameterMap{} : ParameterMap::parse(map), config);
}

// Every property validator at the model's typical preset gives an acceptable verdict (the quick
// tier's non-strict sampling grid, as for every preset but "typical": enough to show the variant
// is sampled consistently, at a tenth of the time).
void expectPropertyValidatorsPass(const ModelEntry& entry) {
    const Preset* typical = entry.findPreset("typical");
    ASSERT_NE(typical, nullptr);
    ModelHandle handle = entry.create(typical->values);
    for (const auto& v : allValidators()) {
        ValidationResult r = runValidator(v, handle, *typical, entry.info.name, Tier::Quick,
                                          caseSeed(v.name, entry.info.name, "typical"), /*strict=*/false);
        EXPECT_TRUE(isAcceptable(r.verdict)) << summaryLine(r);
    }
}

// --- The wrong-but-valid variants --------------------------------------------------------------

// Schlick's approximation with exponent 4 instead of 5: F = f0 + (1 − f0)(1 − cosθd)⁴. Still
// in [f0, 1], so the BRDF stays reciprocal, bounded and consistently sampled.
template <typename T>
struct SchlickExponent4 : SchlickFresnel<T> {
    static constexpr std::string_view kName = "schlick4";
    static SchlickExponent4 fromParameters(const ParameterSet& p) { return {SchlickFresnel<T>::fromParameters(p)}; }
    Rgb<T> operator()(T cosThetaD) const {
        T m = T(1) - std::clamp(cosThetaD, T(0), T(1));
        T m4 = m * m * m * m;
        return this->f0 + (Rgb<T>(T(1)) - this->f0) * m4;
    }
};
template <typename T>
using GgxSchlickExponent4 = CookTorranceModel<T, GgxDistribution, SmithCorrelatedMasking, SchlickExponent4>;

// GGX parameterised by a perceptual roughness r, the convention of most engines: α = r².
// The unsquared variant uses α = r, a valid GGX at another roughness.
template <typename T, bool Squared>
struct GgxByRoughness : CookTorranceGgxSmithCorrelatedSchlick<T> {
    using Base = CookTorranceGgxSmithCorrelatedSchlick<T>;
    static ModelInfo info() {
        ModelInfo m = Base::info();
        m.name = Squared ? "ggx-roughness" : "ggx-roughness-unsquared";
        return m;
    }
    static std::vector<ParameterSpec> schema() {
        std::vector<ParameterSpec> s = {
            {"roughness", ParameterKind::Scalar, 0.01, 1.0, Rgb<double>(0.5), "perceptual roughness"}};
        for (auto& spec : SchlickFresnel<T>::schema()) s.push_back(spec);
        return s;
    }
    static std::vector<Preset> presets() {
        ParameterSet typical = SchlickFresnel<T>::typical();
        return {{"typical", ParameterSet(typical).set("roughness", 0.5), false, ""},
                {"smooth", ParameterSet(typical).set("roughness", 0.2), false, ""}};
    }
    static GgxByRoughness fromParameters(const ParameterSet& p) {
        double r = p.scalar("roughness");
        ParameterSet q;
        q.set("alpha", Squared ? r * r : r).set("f0", p.color("f0"));
        return {Base::fromParameters(q)};
    }
};
template <typename T>
using GgxRoughnessSquared = GgxByRoughness<T, true>;
template <typename T>
using GgxRoughnessUnsquared = GgxByRoughness<T, false>;

// Oren-Nayar with the sign of cos(φi − φo) flipped in the B term: the retro-reflective bump moves
// to forward scattering. Still reciprocal, non-negative and isotropic.
template <typename T>
struct OrenNayarFlippedB : OrenNayar<T> {
    static OrenNayarFlippedB fromParameters(const ParameterSet& p) { return {OrenNayar<T>::fromParameters(p)}; }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        T tangential = wi.x * wo.x + wi.y * wo.y;
        T value = this->a + this->b * std::max(-tangential, T(0)) / std::max(wi.z, wo.z);
        return this->rho * (((wi.z > T(0)) && (wo.z > T(0)) ? value : T(0)) * kInvPi<T>);
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        return sampleCosineWeighted(*this, wo, u);
    }
};

// --- The parameter map -------------------------------------------------------------------------

std::vector<ParameterSpec> scalars(std::initializer_list<std::string> names, double min = 0.0, double max = 10.0) {
    std::vector<ParameterSpec> s;
    for (const auto& n : names) s.push_back({n, ParameterKind::Scalar, min, max, Rgb<double>(0.5), ""});
    return s;
}

double mapped(std::string_view map, std::string_view target, const ParameterSet& candidate) {
    std::vector<ParameterSpec> candidateSchema;
    for (const auto& e : candidate.entries())
        candidateSchema.push_back({e.name, e.kind, -100.0, 100.0, Rgb<double>(0.0), ""});
    auto reference = scalars({std::string(target)}, -1e9, 1e9);
    return ParameterMap::parse(map).apply(reference, candidateSchema, candidate).scalar(target);
}

TEST(ParameterMap, EvaluatesPrecedenceAssociativityAndSqrt) {
    ParameterSet c = ParameterSet{}.set("r", 3.0).set("s", 2.0);
    EXPECT_EQ(mapped("a=r^2", "a", c), 9.0);
    EXPECT_EQ(mapped("a=-r^2", "a", c), -9.0);            // -(r^2)
    EXPECT_EQ(mapped("a=s^r^s", "a", c), 512.0);          // s^(r^s)
    EXPECT_EQ(mapped("a=1+r*s", "a", c), 7.0);
    EXPECT_EQ(mapped("a=(1+r)*s", "a", c), 8.0);
    EXPECT_EQ(mapped("a=r-s-1", "a", c), 0.0);            // (r-s)-1
    EXPECT_EQ(mapped("a = sqrt(r*r + 16) / 5", "a", c), 1.0);
    EXPECT_EQ(mapped("a=2.5e-1", "a", c), 0.25);
}

TEST(ParameterMap, MapsByNameThenDefaultsAndSaysWhich) {
    auto reference = scalars({"alpha", "eta", "k"}, 0.0, 4.0);
    reference[2].defaultValue = Rgb<double>(0.125);
    auto candidate = scalars({"roughness", "eta"});
    ParameterMap map = ParameterMap::parse("alpha=roughness^2");
    ParameterSet out = map.apply(reference, candidate, ParameterSet{}.set("roughness", 0.5).set("eta", 1.5));
    EXPECT_EQ(out.scalar("alpha"), 0.25);
    EXPECT_EQ(out.scalar("eta"), 1.5);
    EXPECT_EQ(out.scalar("k"), 0.125);
    std::string text = map.describe(reference, candidate);
    EXPECT_NE(text.find("alpha = roughness^2"), std::string::npos) << text;
    EXPECT_NE(text.find("eta = eta (same name)"), std::string::npos) << text;
    EXPECT_NE(text.find("k = default 0.125 (not mapped)"), std::string::npos) << text;
}

std::string parseError(std::string_view text) {
    try {
        ParameterMap::parse(text);
    } catch (const ParameterMapError& e) {
        return e.what();
    }
    return "";
}

TEST(ParameterMap, ParseErrorsNameTheTextAndTheColumn) {
    std::string e = parseError("alpha=roughness^^2");
    EXPECT_NE(e.find("'alpha=roughness^^2'"), std::string::npos) << e;
    EXPECT_NE(e.find("column 17"), std::string::npos) << e;
    EXPECT_NE(parseError("alpha=(roughness").find("column 17: expected ')'"), std::string::npos);
    EXPECT_NE(parseError("alpha roughness").find("column 7: expected '='"), std::string::npos);
    EXPECT_NE(parseError("alpha=r,").find("column 9"), std::string::npos);
    EXPECT_NE(parseError("").find("empty"), std::string::npos);
    EXPECT_NE(parseError("alpha=r;eta=1").find("column 8"), std::string::npos);
    EXPECT_NE(parseError("alpha=exp(r)").find("column 10"), std::string::npos);  // no function but sqrt
}

std::string applyError(std::string_view text, const std::vector<ParameterSpec>& reference,
                       const std::vector<ParameterSpec>& candidate, const ParameterSet& values) {
    try {
        ParameterMap::parse(text).apply(reference, candidate, values);
    } catch (const ParameterMapError& e) {
        return e.what();
    }
    return "";
}

TEST(ParameterMap, RejectsUnknownNamesDuplicatesAndValuesOutsideTheRange) {
    auto reference = scalars({"alpha"}, 1e-4, 1.0);
    auto candidate = scalars({"roughness"});
    ParameterSet values = ParameterSet{}.set("roughness", 2.0);
    std::string e = applyError("alpha=rough^2", reference, candidate, values);
    EXPECT_NE(e.find("column 7: 'rough' is not a parameter of the candidate model (it has: roughness)"),
              std::string::npos) << e;
    e = applyError("beta=roughness", reference, candidate, values);
    EXPECT_NE(e.find("'beta' is not a parameter of the reference model (it has: alpha)"), std::string::npos) << e;
    e = applyError("alpha=roughness, alpha=1", reference, candidate, values);
    EXPECT_NE(e.find("column 18: 'alpha' is assigned twice"), std::string::npos) << e;
    e = applyError("alpha=roughness^2", reference, candidate, values);
    EXPECT_NE(e.find("reference parameter 'alpha' = 4 is outside its range [1e-04, 1]"), std::string::npos) << e;
    EXPECT_NE(e.find("roughness=2"), std::string::npos) << e;
    e = applyError("alpha=sqrt(0-roughness)", reference, candidate, values);
    EXPECT_NE(e.find("'alpha' = "), std::string::npos) << e;
    EXPECT_NE(e.find("nan is outside"), std::string::npos) << e;
}

TEST(ParameterMap, AColourForAScalarParameterIsRejected) {
    auto reference = scalars({"alpha"});
    std::vector<ParameterSpec> candidate = {{"kd", ParameterKind::Color, 0.0, 1.0, Rgb<double>(0.5), ""}};
    std::string e = applyError("alpha=kd", reference, candidate, ParameterSet{}.set("kd", Rgb<double>(0.1, 0.2, 0.3)));
    EXPECT_NE(e.find("'alpha' is a scalar but gets the colour 0.1,0.2,0.3"), std::string::npos) << e;
}

// --- The default tolerance -----------------------------------------------------------------------

// The input-condition part of the tolerance alone (no allowance for the reference's own float
// rounding) already covers a float evaluation of well-conditioned formulas at their typical
// settings: the derivation of kDifferentialTolerance, checked.
TEST(Differential, FloatRoundingOfWellConditionedModelsIsWithinTheConditionScaledTolerance) {
    DifferentialConfig config;
    config.comparePdf = false;
    config.compareSampling = false;
    config.referenceRoundingFactor = 0.0;
    for (const char* name : {"lambert", "oren-nayar", "oren-nayar-fujii", "lommel-seeliger",
                             "cook-torrance-ggx-smith-correlated-schlick", "cook-torrance-beckmann-v-cavity-schlick"}) {
        const ModelEntry& entry = builtin(name);
        ValidationResult r = compareWithReference(floatEvaluated(entry), {entry.findPreset("typical")},
                                                  builtinReference(entry), ParameterMap{}, config);
        EXPECT_EQ(r.verdict, Verdict::Pass) << summaryLine(r);
        for (const auto& m : r.measures)
            if (m.name == "eval worst error / allowed") std::cout << name << ": float error / allowed " << m.value << "\n";
    }
}

// A real difference is flagged: the same model at a parameter a thousandth away.
TEST(Differential, ASmallRealDifferenceIsFlagged) {
    const ModelEntry& lambert = builtin("lambert");
    ValidationResult r = compare(lambert, "lambert", "kd=kd*0.999");
    EXPECT_EQ(r.verdict, Verdict::Fail) << summaryLine(r);
    EXPECT_NEAR(r.figure, 0.001 / 0.999, 1e-12);  // |k − 0.999k| / 0.999k
    EXPECT_EQ(compare(lambert, "lambert", "kd=kd").verdict, Verdict::Pass);
}

TEST(Differential, ResultNamesTheMapTheDefaultsAndTheErrors) {
    ValidationResult r = compare(makeEntry<GgxRoughnessSquared>(), "cook-torrance-ggx-smith-correlated-schlick",
                                 "alpha=roughness^2");
    EXPECT_EQ(r.validator, "differential");
    EXPECT_EQ(r.preset, "sweep");
    bool mapNoted = false;
    for (const auto& note : r.notes) mapNoted = mapNoted || note.find("alpha = roughness^2; f0 = f0 (same name)") != std::string::npos;
    EXPECT_TRUE(mapNoted);
    std::vector<std::string> names;
    for (const auto& m : r.measures) names.push_back(m.name);
    for (const char* wanted : {"eval max relative error", "eval RMS relative error", "pdf max relative error",
                               "pdf RMS relative error", "sampling min p-value"})
        EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
}

TEST(Differential, AMapOutsideTheReferenceRangeIsBadInput) {
    // roughness-max = 1 maps to alpha = 2, outside GGX's [1e-4, 1].
    EXPECT_THROW(compare(makeEntry<GgxRoughnessSquared>(), "cook-torrance-ggx-smith-correlated-schlick",
                         "alpha=roughness*2"),
                 ParameterMapError);
}

// --- Wrong but valid: every property validator passes, the differential check does not ---------

TEST(WrongButValid, SchlickExponentFourIsCaughtAwayFromNormalIncidence) {
    const ModelEntry wrong = makeEntry<GgxSchlickExponent4>();
    expectPropertyValidatorsPass(wrong);
    ValidationResult r = compare(wrong, "cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_EQ(r.verdict, Verdict::Fail) << summaryLine(r);
    EXPECT_EQ(r.worst.what.rfind("eval", 0), 0u) << r.worst.what;
    // F4/F5 − 1 = (1 − f0)m⁴(1 − m)/F5 with m = 1 − cosθd: zero at normal incidence on the
    // microfacet (cosθd = 1), so the worst case is away from wi = wo.
    double cosThetaD = 0.5 * length(r.worst.wi + r.worst.wo);
    EXPECT_LT(cosThetaD, 0.99) << r.worst.wi << " " << r.worst.wo;
    // The correct model, evaluated in float, passes the same comparison.
    EXPECT_EQ(compare(floatEvaluated(builtin("cook-torrance-ggx-smith-correlated-schlick")),
                      "cook-torrance-ggx-smith-correlated-schlick").verdict,
              Verdict::Pass);
}

TEST(WrongButValid, RoughnessNotSquaredIsCaughtAwayFromRoughnessOne) {
    const ModelEntry wrong = makeEntry<GgxRoughnessUnsquared>();
    expectPropertyValidatorsPass(wrong);
    ValidationResult r = compare(wrong, "cook-torrance-ggx-smith-correlated-schlick", "alpha=roughness^2");
    ASSERT_EQ(r.verdict, Verdict::Fail) << summaryLine(r);
    // At roughness = 1 the two conventions agree (1² = 1): the worst case is elsewhere.
    EXPECT_EQ(r.worst.parameters.find("roughness=1 "), std::string::npos) << r.worst.parameters;
    ValidationResult right = compare(makeEntry<GgxRoughnessSquared>(), "cook-torrance-ggx-smith-correlated-schlick",
                                     "alpha=roughness^2");
    EXPECT_EQ(right.verdict, Verdict::Pass) << summaryLine(right);
}

TEST(WrongButValid, OrenNayarWithAFlippedBTermIsCaughtWhereTheBTermActs) {
    const ModelEntry wrong = makeEntry<OrenNayarFlippedB>();
    expectPropertyValidatorsPass(wrong);
    ValidationResult r = compare(wrong, "oren-nayar");
    ASSERT_EQ(r.verdict, Verdict::Fail) << summaryLine(r);
    // The two agree where cos(φi − φo) = 0 or σ = 0: the worst case has a tangential part.
    double tangential = r.worst.wi.x * r.worst.wo.x + r.worst.wi.y * r.worst.wo.y;
    EXPECT_GT(std::abs(tangential), 1e-3) << r.worst.wi << " " << r.worst.wo;
    EXPECT_FALSE(r.worst.parameters.ends_with("sigma=0")) << r.worst.parameters;
    EXPECT_EQ(compare(floatEvaluated(builtin("oren-nayar")), "oren-nayar").verdict, Verdict::Pass);
}

TEST(WrongButValid, BeckmannWhereGgxIsNamedIsCaughtInEvalAndSampling) {
    const ModelEntry& wrong = builtin("cook-torrance-beckmann-smith-correlated-schlick");
    expectPropertyValidatorsPass(wrong);
    ValidationResult r = compare(wrong, "cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_EQ(r.verdict, Verdict::Fail) << summaryLine(r);
    double minP = 1.0;
    for (const auto& m : r.measures)
        if (m.name == "sampling min p-value") minP = m.value;
    EXPECT_LT(minP, 1e-6);  // the sample distributions differ too
}

// --- Pinned values: a reviewable subsample of the grid -----------------------------------------

TEST(PinnedValues, PinCountPairsHalfOfThemGrazingSpreadOverTheGrid) {
    const std::uint64_t seed = 7;
    const auto all = differentialPairs(Tier::Quick, seed, DeclaredPrecision::Float32);
    const auto pinned = pinnedPairs(Tier::Quick, seed, 64);
    ASSERT_EQ(pinned.size(), 64u);
    int grazing = 0;
    double smallest = 1.0, largest = 0.0;
    for (const auto& [wi, wo] : pinned) {
        double c = std::min(wi.z, wo.z);
        grazing += c <= kGrazingPinCosine;
        smallest = std::min(smallest, c);
        largest = std::max(largest, c);
        // Every pick is one of the compared pairs.
        auto same = [](const Vec3<double>& a, const Vec3<double>& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
        EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const auto& p) { return same(p.first, wi) && same(p.second, wo); }));
    }
    EXPECT_EQ(grazing, 32);
    EXPECT_LE(smallest, 1e-6);  // the grid's most grazing rows are reached
    EXPECT_GE(largest, 0.95);   // and its near-normal ones
    EXPECT_EQ(pinnedPairs(Tier::Quick, seed, all.size() + 1).size(), all.size());
    // Records: one per pinned pair and preset.
    const ModelEntry& lambert = builtin("lambert");
    EXPECT_EQ(pinValues(lambert, allPresets(lambert), Tier::Quick, seed, 10).size(), 10 * lambert.presets.size());
}

}  // namespace
}  // namespace shadecheck
