// A studio's GGX, parameterised by a perceptual roughness as most engines are: alpha = roughness².
// Its CMake declaration (REFERENCE cook-torrance-ggx-smith-correlated-schlick
// MAP "alpha=roughness^2") says which function it must be. The second model forgot the square:
// a valid GGX at another roughness, reciprocal, energy-conserving and consistently sampled, so
// every property validator passes it; only the comparison with the reference rejects it.
#include "conformance/conformance.h"
#include "models/cook_torrance.h"

namespace {

using namespace shadecheck;

template <typename T, bool kSquared>
struct MyGgxModel : CookTorranceGgxSmithCorrelatedSchlick<T> {
    using Base = CookTorranceGgxSmithCorrelatedSchlick<T>;

    static ModelInfo info() {
        ModelInfo m = Base::info();
        m.name = kSquared ? "my-ggx" : "my-ggx-unsquared";
        m.summary = "a studio's GGX by perceptual roughness";
        return m;
    }
    static std::vector<ParameterSpec> schema() {
        std::vector<ParameterSpec> s = {
            {"roughness", ParameterKind::Scalar, 0.2, 1.0, Rgb<double>(0.5), "perceptual roughness"}};
        for (auto& spec : SchlickFresnel<T>::schema()) s.push_back(spec);
        return s;
    }
    static std::vector<Preset> presets() {
        return {{"typical", ParameterSet(SchlickFresnel<T>::typical()).set("roughness", 0.5), false, ""}};
    }
    static MyGgxModel fromParameters(const ParameterSet& p) {
        const double r = p.scalar("roughness");
        ParameterSet ggx;
        ggx.set("alpha", kSquared ? r * r : r).set("f0", p.color("f0"));  // the bug: alpha = r
        return {Base::fromParameters(ggx)};
    }
};

template <typename T>
using MyGgx = MyGgxModel<T, true>;
template <typename T>
using MyGgxUnsquared = MyGgxModel<T, false>;

}  // namespace

std::vector<shadecheck::ModelEntry> shadecheck::conformanceModels() {
    return {makeEntry<MyGgx>(), makeEntry<MyGgxUnsquared>()};
}
