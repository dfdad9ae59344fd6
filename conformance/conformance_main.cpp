// The GoogleTest cases of a user's conformance test: every model of conformanceModels() at every
// preset runs every validator; a verdict that contradicts the model's claims fails the case with
// the worst case found and the command that reproduces it. With a declared reference
// (conformance_reference.h), every model also gets a differential case per reference kind.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "conformance/conformance.h"
#include "conformance/conformance_reference.h"
#include "report/reference_values_file.h"
#include "validators/differential.h"
#include "validators/pinned_values.h"
#include "validators/suite.h"

namespace shadecheck {
namespace {

struct Case {
    const ModelEntry* model;
    const Preset* preset;
};

// gtest prints the case in test listings and failures.
void PrintTo(const Case& c, std::ostream* os) { *os << c.model->info.name << "/" << c.preset->name; }

const std::vector<ModelEntry>& models() {
    static const std::vector<ModelEntry> m = conformanceModels();
    return m;
}

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const auto& m : models())
        for (const auto& p : m.presets) out.push_back({&m, &p});
    return out;
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    std::string name = info.param.model->info.name + "__" + info.param.preset->name, out;
    for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
    return out;
}

Tier tierFromEnvironment() {
    Tier tier = Tier::Quick;
    if (const char* t = std::getenv("SHADECHECK_TIER")) parseTier(t, tier);
    return tier;
}

class Conformance : public ::testing::TestWithParam<Case> {};

TEST_P(Conformance, VerdictsMatchTheClaims) {
    const Case& c = GetParam();
    ModelHandle handle = c.model->create(c.preset->values);
    Tier tier = tierFromEnvironment();
    for (const auto& validator : allValidators()) {
        ValidationResult r = runValidator(validator, handle, *c.preset, c.model->info.name, tier,
                                          caseSeed(validator.name, c.model->info.name, c.preset->name),
                                          c.preset->name == "typical");
        std::cout << summaryLine(r) << "\n";
        EXPECT_TRUE(isAcceptable(r.verdict)) << summaryLine(r) << "\n  worst case: " << r.worst.what
                                             << "\n  parameters: " << r.worst.parameters << "\n  " << r.message;
    }
}

INSTANTIATE_TEST_SUITE_P(Shadecheck, Conformance, ::testing::ValuesIn(cases()), caseName);

// --- The differential check against the declared reference ----------------------------------

enum class ReferenceKind { Model, PinnedValues };

struct DifferentialCase {
    const ModelEntry* model;
    ReferenceKind kind;
};

void PrintTo(const DifferentialCase& c, std::ostream* os) {
    *os << c.model->info.name << (c.kind == ReferenceKind::Model ? "/reference" : "/pinned-values");
}

const ConformanceReference& declaredReference() {
    static const ConformanceReference r = conformanceReference();
    return r;
}

std::vector<DifferentialCase> differentialCases() {
    std::vector<DifferentialCase> out;
    for (const auto& m : models()) {
        if (!declaredReference().model.empty()) out.push_back({&m, ReferenceKind::Model});
        if (!declaredReference().referenceValues.empty()) out.push_back({&m, ReferenceKind::PinnedValues});
    }
    return out;
}

std::string differentialCaseName(const ::testing::TestParamInfo<DifferentialCase>& info) {
    std::string name = info.param.model->info.name + (info.param.kind == ReferenceKind::Model ? "__reference" : "__pinned_values"), out;
    for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
    return out;
}

// The same comparison `shadecheck validate --reference/--reference-values` makes, with its seed.
ValidationResult compareWithDeclared(const DifferentialCase& c, const ConformanceReference& declared) {
    DifferentialConfig config;
    config.tier = tierFromEnvironment();
    if (declared.tolerance > 0.0) config.tolerance = declared.tolerance;
    config.comparePdf = config.compareSampling = !declared.evalOnly;
    const std::string& name = c.model->info.name;
    if (c.kind == ReferenceKind::PinnedValues) {
        config.seed = caseSeed("differential", name, std::filesystem::path(declared.referenceValues).filename().string());
        return compareWithPinnedValues(*c.model, readReferenceValues(declared.referenceValues), config);
    }
    const ModelEntry* reference = findModel(declared.model);
    if (!reference) {
        std::string known;
        for (const auto& e : builtinModels()) known += (known.empty() ? "" : ", ") + e.info.name;
        throw ParameterError("REFERENCE: no built-in model is named '" + declared.model + "' (known: " + known + ")");
    }
    config.seed = caseSeed("differential", name, declared.model);
    std::vector<const Preset*> presets;
    for (const auto& p : c.model->presets) presets.push_back(&p);
    return compareWithReference(*c.model, presets, builtinReference(*reference),
                                declared.map.empty() ? ParameterMap{} : ParameterMap::parse(declared.map), config);
}

class Differential : public ::testing::TestWithParam<DifferentialCase> {};

TEST_P(Differential, MatchesTheReference) {
    const ConformanceReference& declared = declaredReference();
    ValidationResult r;
    try {
        r = compareWithDeclared(GetParam(), declared);
    } catch (const ParameterError& e) {  // a bad map, an unknown reference, a record with bad parameters
        FAIL() << "bad input in shadecheck_add_conformance: " << e.what();
    } catch (const ReferenceValuesError& e) {
        FAIL() << "bad input in shadecheck_add_conformance: REFERENCE_VALUES " << e.what();
    }
    std::cout << summaryLine(r) << "\n";
    for (const auto& note : r.notes) std::cout << "  " << note << "\n";
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    EXPECT_TRUE(isAcceptable(r.verdict)) << summaryLine(r) << "\n  worst case: wi=" << r.worst.wi << " wo=" << r.worst.wo
                                         << ": " << r.worst.what << "\n  parameters: " << r.worst.parameters << "\n  "
                                         << r.message << "\n  reproduce: <this test> --gtest_filter='"
                                         << test->test_suite_name() << "." << test->name() << "'";
}

INSTANTIATE_TEST_SUITE_P(Shadecheck, Differential, ::testing::ValuesIn(differentialCases()), differentialCaseName);
// A target without REFERENCE or REFERENCE_VALUES has no differential case.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Differential);

}  // namespace
}  // namespace shadecheck
