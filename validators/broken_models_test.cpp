// Deliberately broken variants of correct models, each a bug seen in real renderers, and the
// validator that must catch it. Each variant keeps the claims of the model it breaks, so a
// caught bug is a Fail; each test also runs the correct model through the same validator to show
// the validator does not simply fail everything.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "models/blinn_phong.h"
#include "models/fresnel.h"
#include "models/lambert.h"
#include "models/mirror.h"
#include "models/phong.h"
#include "models/registry.h"
#include "validators/suite.h"

namespace shadecheck {
namespace {

// --- The broken variants -------------------------------------------------------------------

// pbrt-v4#207/#215: wi and wo swapped between sampling and evaluation (in `sample` only).
template <typename T>
struct LambertSwappedInSample : Lambert<T> {
    static LambertSwappedInSample fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = sampleCosineHemisphere(u);
        return makeSample(wi, this->eval(wo, wi), this->pdf(wo, wi), Lobe::Diffuse);
    }
};

// A pdf missing its cosθ: cosine-weighted sampling, but pdf() returns 1/π.
template <typename T>
struct LambertPdfMissingCosine : Lambert<T> {
    static LambertPdfMissingCosine fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const {
        return (wi.z > T(0) && wo.z > T(0)) ? kInvPi<T> : T(0);
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = sampleCosineHemisphere(u);
        return makeSample(wi, this->eval(wi, wo), pdf(wi, wo), Lobe::Diffuse);
    }
};

// A missing 1/π: f = kd.
template <typename T>
struct LambertMissingInvPi : Lambert<T> {
    static LambertMissingInvPi fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        return this->kd * select((wi.z > T(0)) & (wo.z > T(0)), T(1), T(0));
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = sampleCosineHemisphere(u);
        return makeSample(wi, eval(wi, wo), this->pdf(wi, wo), Lobe::Diffuse);
    }
};

// A normalization off by a constant factor: 0.97/π (a white surface that loses 3%).
template <typename T>
struct LambertNormalizationOff : Lambert<T> {
    static LambertNormalizationOff fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        return this->kd * select((wi.z > T(0)) & (wo.z > T(0)), T(0.97) * kInvPi<T>, T(0));
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = sampleCosineHemisphere(u);
        return makeSample(wi, eval(wi, wo), this->pdf(wi, wo), Lobe::Diffuse);
    }
};

// A NaN at exact grazing incidence: a cosine divided by itself, 0/0 at cosθi = 0.
template <typename T>
struct LambertNanAtGrazing : Lambert<T> {
    static LambertNanAtGrazing fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        return this->kd * select((wi.z >= T(0)) & (wo.z > T(0)), kInvPi<T> * wi.z / wi.z, T(0));
    }
};

// A non-reciprocal extra term: f = kd/π (1 + 0.1 (cosθo − cosθi)).
template <typename T>
struct LambertNonReciprocalTerm : Lambert<T> {
    static LambertNonReciprocalTerm fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        T value = kInvPi<T> * (T(1) + T(0.1) * (wo.z - wi.z));
        return this->kd * select((wi.z > T(0)) & (wo.z > T(0)), value, T(0));
    }
};

// A pdf that integrates to 0.9 (sample and pdf agree with each other, not with the density).
template <typename T>
struct LambertPdfIntegratesTo09 : Lambert<T> {
    static LambertPdfIntegratesTo09 fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const { return T(0.9) * Lambert<T>::pdf(wi, wo); }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = sampleCosineHemisphere(u);
        return makeSample(wi, this->eval(wi, wo), pdf(wi, wo), Lobe::Diffuse);
    }
};

// pbrt-v4#313: cosθ = √u with no guard: u = 0 gives wi on the horizon, pdf 0, weight 0/0.
template <typename T>
struct LambertUnguardedWarp : Lambert<T> {
    static LambertUnguardedWarp fromParameters(const ParameterSet& p) { return {Lambert<T>::fromParameters(p)}; }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        T z = std::sqrt(u.x), r = std::sqrt(T(1) - u.x), phi = T(2) * kPi<T> * u.y;
        Vec3<T> wi{r * std::cos(phi), r * std::sin(phi), z};
        T pdf = z * kInvPi<T>;
        Rgb<T> f = this->kd * kInvPi<T>;
        return BrdfSample<T>{wi, f, pdf, f * (wi.z / pdf), Lobe::Diffuse};
    }
};

// A reflection vector with a sign error in the mirror: w − 2(w·n)n instead of 2(w·n)n − w.
template <typename T>
struct MirrorReflectionSignError : Mirror<T> {
    static MirrorReflectionSignError fromParameters(const ParameterSet& p) { return {Mirror<T>::fromParameters(p)}; }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T>, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> n{T(0), T(0), T(1)};
        Vec3<T> wi = wo - T(2) * dot(wo, n) * n;
        Rgb<T> weight = this->rhoS;
        return BrdfSample<T>{wi, weight / std::abs(wi.z), T(1), weight, Lobe::Delta};
    }
};

// The Phong lobe sampled about wo itself instead of its mirror (a sign error in the sampled
// reflection vector; eval and pdf are right).
template <typename T>
struct PhongSampledAboutWrongAxis : PhongNormalized<T> {
    static PhongSampledAboutWrongAxis fromParameters(const ParameterSet& p) {
        return {PhongNormalized<T>::fromParameters(p)};
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> axis{wo.x, wo.y, wo.z};  // should be reflectAboutNormal(wo)
        Vec3<T> wi = Frame<T>::fromNormal(axis).toWorld(sampleCosinePowerLobe(u, this->ke));
        return makeSample(wi, this->eval(wi, wo), this->pdf(wi, wo), Lobe::Glossy);
    }
};

// Mitsuba3#134: a weight that disagrees with f·cosθi/pdf (the cosine forgotten).
template <typename T>
struct PhongWeightMissingCosine : PhongNormalized<T> {
    static PhongWeightMissingCosine fromParameters(const ParameterSet& p) {
        return {PhongNormalized<T>::fromParameters(p)};
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T uLobe) const {
        auto s = PhongNormalized<T>::sample(wo, u, uLobe);
        if (s) s->weight = s->f / s->pdf;
        return s;
    }
};

// Energy gain at high roughness: a normalization (ke+2)/(2π)·(1 + 1/(1+ke)) that is right for
// sharp lobes and 50% too large for the broadest (ke = 1).
template <typename T>
struct PhongGainAtHighRoughness : PhongNormalized<T> {
    static PhongGainAtHighRoughness fromParameters(const ParameterSet& p) {
        return {PhongNormalized<T>::fromParameters(p)};
    }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        return PhongNormalized<T>::eval(wi, wo) * (T(1) + T(1) / (T(1) + this->ke));
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = samplePhongLobe(wo, u, this->ke);
        return makeSample(wi, eval(wi, wo), this->pdf(wi, wo), Lobe::Glossy);
    }
};

// An anisotropic error in an isotropic model: the half vector's x stretched by 5% before use.
template <typename T>
struct BlinnPhongAnisotropicError : BlinnPhongNormalized<T> {
    static BlinnPhongAnisotropicError fromParameters(const ParameterSet& p) {
        return {BlinnPhongNormalized<T>::fromParameters(p)};
    }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        Vec3<T> sum = wi + wo;
        sum.x *= T(1.05);
        T cosThetaH = std::max(sum.z / length(sum), T(0));
        T value = std::pow(cosThetaH, this->ke) * (this->ke + T(8)) * T(0.125) * kInvPi<T>;
        return this->ks * select((wi.z > T(0)) & (wo.z > T(0)), value, T(0));
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = reflect(wo, sampleCosinePowerLobe(u, this->ke));
        return makeSample(wi, eval(wi, wo), this->pdf(wi, wo), Lobe::Glossy);
    }
};

// A specular lobe times Schlick's Fresnel (F0 = 0.04): correct at wi·h, broken at cosθi (the
// Fresnel term evaluated at the wrong angle makes f non-reciprocal).
template <typename T, bool WrongAngle>
struct FresnelBlinnPhongModel : BlinnPhongNormalized<T> {
    static ModelInfo info() {
        ModelInfo m = BlinnPhongNormalized<T>::info();
        m.name = WrongAngle ? "test-fresnel-wrong-angle" : "test-fresnel-half-vector";
        return m;
    }
    static FresnelBlinnPhongModel fromParameters(const ParameterSet& p) {
        return {BlinnPhongNormalized<T>::fromParameters(p)};
    }
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        Vec3<T> h = halfVector(wi, wo);
        T cosine = WrongAngle ? wi.z : dot(wi, h);
        return BlinnPhongNormalized<T>::eval(wi, wo) * fresnelSchlick(cosine, T(0.04));
    }
    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = reflect(wo, sampleCosinePowerLobe(u, this->ke));
        return makeSample(wi, eval(wi, wo), this->pdf(wi, wo), Lobe::Glossy);
    }
};
template <typename T>
using FresnelAtWrongAngle = FresnelBlinnPhongModel<T, true>;
template <typename T>
using FresnelAtHalfVector = FresnelBlinnPhongModel<T, false>;

// --- Running them --------------------------------------------------------------------------

// The model's preset `name` with every parameter filled in from the schema's defaults.
template <template <typename> class M>
Preset presetOf(const std::string& name) {
    for (const Preset& p : withRangeEndPresets(M<double>::presets(), M<double>::schema()))
        if (p.name == name) return p;
    throw std::invalid_argument("no preset " + name);
}

// Every broken variant is judged in both precisions its instantiations are built in: a fault must
// still be caught when the tolerances widen to float's (issue 15), and the control still pass.
constexpr DeclaredPrecision kPrecisions[] = {DeclaredPrecision::Float64, DeclaredPrecision::Float32};

template <template <typename> class M>
ValidationResult validate(const std::string& validator, const std::string& preset,
                          DeclaredPrecision precision = DeclaredPrecision::Float64) {
    const ValidatorSpec* spec = findValidator(validator);
    if (spec == nullptr) throw std::invalid_argument("no validator " + validator);
    Preset p = presetOf<M>(preset);
    ModelHandle handle = ModelHandle::make<M>(p.values).judgedAt(precision);
    ValidationResult r = runValidator(*spec, handle, p, M<double>::info().name, Tier::Quick,
                                      caseSeed(validator, "broken", preset), /*strict=*/false);
    std::cout << summaryLine(r) << "\n";
    for (const auto& note : r.notes) std::cout << "  note: " << note << "\n";
    return r;
}

// Caught: the broken model fails; control: the correct one passes the same validator.
template <template <typename> class Broken, template <typename> class Correct>
void expectCaught(const std::string& validator, const std::string& preset) {
    for (DeclaredPrecision precision : kPrecisions) {
        SCOPED_TRACE(toString(precision));
        EXPECT_EQ(validate<Broken>(validator, preset, precision).verdict, Verdict::Fail) << "not caught by " << validator;
        EXPECT_EQ(validate<Correct>(validator, preset, precision).verdict, Verdict::Pass) << "control fails " << validator;
    }
}

TEST(BrokenModels, WiWoSwappedInSampleOnlyIsCaughtBySampling) {
    expectCaught<LambertSwappedInSample, Lambert>("sampling", "typical");
}

TEST(BrokenModels, PdfMissingItsCosineIsCaughtBySampling) {
    expectCaught<LambertPdfMissingCosine, Lambert>("sampling", "typical");
}

TEST(BrokenModels, MissingInvPiIsCaughtByEnergyAndFurnace) {
    expectCaught<LambertMissingInvPi, Lambert>("energy", "typical");
    expectCaught<LambertMissingInvPi, Lambert>("furnace", "white");
}

TEST(BrokenModels, FresnelAtTheWrongAngleIsCaughtByReciprocity) {
    expectCaught<FresnelAtWrongAngle, FresnelAtHalfVector>("reciprocity", "typical");
}

TEST(BrokenModels, MirrorReflectionSignErrorIsCaughtBySampling) {
    expectCaught<MirrorReflectionSignError, Mirror>("sampling", "typical");
}

TEST(BrokenModels, PhongSampledAboutTheWrongAxisIsCaughtBySampling) {
    expectCaught<PhongSampledAboutWrongAxis, PhongNormalized>("sampling", "typical");
}

TEST(BrokenModels, NormalizationOffByAConstantIsCaughtByTheFurnace) {
    expectCaught<LambertNormalizationOff, Lambert>("furnace", "white");
}

TEST(BrokenModels, NanAtExactGrazingIsCaughtByFinitenessAndStability) {
    expectCaught<LambertNanAtGrazing, Lambert>("finiteness", "typical");
    expectCaught<LambertNanAtGrazing, Lambert>("stability", "typical");
}

TEST(BrokenModels, NonReciprocalExtraTermIsCaughtByReciprocity) {
    expectCaught<LambertNonReciprocalTerm, Lambert>("reciprocity", "typical");
}

TEST(BrokenModels, WeightDisagreeingWithFCosOverPdfIsCaughtBySampling) {
    expectCaught<PhongWeightMissingCosine, PhongNormalized>("sampling", "typical");
}

TEST(BrokenModels, AnisotropicErrorInAnIsotropicModelIsCaughtByIsotropy) {
    expectCaught<BlinnPhongAnisotropicError, BlinnPhongNormalized>("isotropy", "typical");
}

TEST(BrokenModels, EnergyGainAtHighRoughnessIsCaughtByEnergy) {
    expectCaught<PhongGainAtHighRoughness, PhongNormalized>("energy", "broad");
    // At the sharp setting the same bug is within 0.1% and is rightly not called a gain.
    for (DeclaredPrecision precision : kPrecisions)
        EXPECT_EQ(validate<PhongGainAtHighRoughness>("energy", "sharp", precision).verdict, Verdict::Pass)
            << toString(precision);
}

TEST(BrokenModels, PdfIntegratingToNineTenthsIsCaughtBySampling) {
    for (DeclaredPrecision precision : kPrecisions) {
        SCOPED_TRACE(toString(precision));
        ValidationResult r = validate<LambertPdfIntegratesTo09>("sampling", "typical", precision);
        EXPECT_EQ(r.verdict, Verdict::Fail);
        // The statistical failure was re-run with ten times the samples before it counted.
        ASSERT_EQ(r.runs.size(), 2u);
        EXPECT_EQ(r.runs[1].samples, 10 * r.runs[0].samples);
        EXPECT_NE(r.runs[1].seed, r.runs[0].seed);
    }
}

TEST(BrokenModels, UnguardedWarpAtTheEdgeOfTheUnitSquareIsCaughtByFiniteness) {
    expectCaught<LambertUnguardedWarp, Lambert>("finiteness", "typical");
}

}  // namespace
}  // namespace shadecheck
