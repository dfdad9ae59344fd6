#include "models/registry.h"

#include "models/blinn.h"
#include "models/blinn_phong.h"
#include "models/cook_torrance.h"
#include "models/kulla_conty.h"
#include "models/lambert.h"
#include "models/lommel_seeliger.h"
#include "models/mirror.h"
#include "models/oren_nayar.h"
#include "models/phong.h"
#include "models/povray_finish.h"
#include "models/ward.h"

namespace shadecheck {

const char* toString(Precision p) {
    switch (p) {
        case Precision::Float: return "float";
        case Precision::Double: return "double";
        case Precision::LongDouble: return "long double";
    }
    return "?";
}

const Preset* ModelEntry::findPreset(std::string_view name) const {
    for (const auto& p : presets)
        if (p.name == name) return &p;
    return nullptr;
}

std::vector<Preset> withRangeEndPresets(std::vector<Preset> named,
                                        const std::vector<ParameterSpec>& schema) {
    // Named presets may give only the parameters they care about; fill in the defaults.
    for (auto& preset : named) {
        ParameterSet full = ParameterSet::defaults(schema);
        for (const auto& e : preset.values.entries()) full.set(e.name, e.value);  // keeps the schema's kind
        preset.values = full;
    }
    for (const auto& spec : schema) {
        for (bool atMax : {false, true}) {
            ParameterSet values = ParameterSet::defaults(schema);
            double end = atMax ? spec.max : spec.min;
            if (spec.kind == ParameterKind::Color) values.set(spec.name, Rgb<double>(end));
            else values.set(spec.name, end);
            named.push_back({spec.name + (atMax ? "-max" : "-min"), values, false,
                             "end of the declared range of " + spec.name});
        }
    }
    return named;
}

namespace {

// A built-in model that is also judged in binary16 (--precision float16).
template <template <typename> class M>
ModelEntry alsoInHalf() {
    return makeEntry<M, double, HalfInstantiation::Built>();
}

}  // namespace

const std::vector<ModelEntry>& builtinModels() {
    static const std::vector<ModelEntry> models = {
        alsoInHalf<Lambert>(),
        makeEntry<Mirror>(),
        makeEntry<MirrorFresnel>(),
        makeEntry<PhongLecture>(),
        makeEntry<Phong>(),
        makeEntry<PhongNormalized>(),
        makeEntry<BlinnPhongLecture>(),
        makeEntry<BlinnPhong>(),
        alsoInHalf<BlinnPhongNormalized>(),
        makeEntry<BlinnPhongNormalizedExact>(),
        makeEntry<Blinn>(),
        makeEntry<CookTorranceBeckmannVCavityDielectric>(),
        makeEntry<CookTorranceBeckmannVCavityConductor>(),
        makeEntry<CookTorranceBeckmannVCavitySchlick>(),
        makeEntry<CookTorranceBeckmannSmithSeparableDielectric>(),
        makeEntry<CookTorranceBeckmannSmithSeparableConductor>(),
        makeEntry<CookTorranceBeckmannSmithSeparableSchlick>(),
        makeEntry<CookTorranceBeckmannSmithCorrelatedDielectric>(),
        makeEntry<CookTorranceBeckmannSmithCorrelatedConductor>(),
        makeEntry<CookTorranceBeckmannSmithCorrelatedSchlick>(),
        makeEntry<CookTorranceGgxVCavityDielectric>(),
        makeEntry<CookTorranceGgxVCavityConductor>(),
        makeEntry<CookTorranceGgxVCavitySchlick>(),
        makeEntry<CookTorranceGgxSmithSeparableDielectric>(),
        makeEntry<CookTorranceGgxSmithSeparableConductor>(),
        makeEntry<CookTorranceGgxSmithSeparableSchlick>(),
        makeEntry<CookTorranceGgxSmithCorrelatedDielectric>(),
        makeEntry<CookTorranceGgxSmithCorrelatedConductor>(),
        alsoInHalf<CookTorranceGgxSmithCorrelatedSchlick>(),
        makeEntry<CookTorranceGgxSmithCorrelatedSchlickDielectric>(),
        makeEntry<GgxKullaContyModel>(),
        makeEntry<PhongNormalizedPolyPow35>(),
        makeEntry<BlinnPhongNormalizedPolyPow24>(),
        makeEntry<BlinnPhongNormalizedPolyPow35>(),
        makeEntry<BlinnPhongNormalizedPolyPow47>(),
        makeEntry<OrenNayar>(),
        makeEntry<OrenNayarFujii>(),
        makeEntry<LommelSeeliger>(),
        makeEntry<Ward>(),
        makeEntry<PovrayFinish>(),
    };
    return models;
}

const ModelEntry* findModel(std::string_view name) {
    for (const auto& m : builtinModels())
        if (m.info.name == name) return &m;
    return nullptr;
}

}  // namespace shadecheck
