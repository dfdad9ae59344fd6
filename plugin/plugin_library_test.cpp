#include "plugin/plugin_library.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace shadecheck {
namespace {

std::string plugin(const char* kind) { return std::string(TEST_PLUGIN_DIR) + "/test_plugin_" + kind + ".so"; }

TEST(PluginLibrary, LoadsAModelWithItsClaimsSchemaAndPresets) {
    auto library = PluginLibrary::open(plugin("good"));
    auto models = library->models();
    ASSERT_EQ(models.size(), 1u);
    const ModelEntry& m = models.front();
    EXPECT_EQ(m.info.name, "test-lambert");
    EXPECT_TRUE(m.info.claims.reciprocal);
    ASSERT_EQ(m.schema.size(), 1u);
    EXPECT_EQ(m.schema[0].kind, ParameterKind::Color);
    ASSERT_NE(m.findPreset("white"), nullptr);
    EXPECT_TRUE(m.findPreset("white")->lossless);
    EXPECT_NE(m.findPreset("kd-max"), nullptr) << "range-end presets are generated as for built-in models";
    ModelHandle h = m.create(m.findPreset("typical")->values);
    EXPECT_NEAR(h.eval({0, 0, 1}, {0, 0.6, 0.8}).g, 0.5 / M_PI, 1e-15);
    // Without its own sampler the host samples the cosine hemisphere, consistently with pdf.
    auto s = h.sample({0, 0, 1}, {0.3, 0.4}, 0.5);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->pdf, h.pdf(s->wi, {0, 0, 1}), 1e-15);
    EXPECT_FALSE(h.hasPrecision(Precision::Float));
    EXPECT_THROW(m.create(ParameterSet::defaults(m.schema).set("kd", Rgb<double>(2.0))), ParameterError);
}

void expectLoadError(const std::string& path, const std::string& fragment) {
    try {
        PluginLibrary::open(path);
        ADD_FAILURE() << "loaded " << path;
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "the message names the file";
    }
}

TEST(PluginLibrary, RefusesBadLibrariesWithAClearMessage) {
    expectLoadError(plugin("no_symbol"), "missing symbol 'shadecheck_plugin'");
    expectLoadError(plugin("wrong_abi"), "plugin ABI version 99, but this shadecheck supports versions 1 to 3");
    expectLoadError(plugin("nonexistent"), "no such plugin library");
    expectLoadError(std::string(TEST_PLUGIN_DIR) + "/CMakeFiles", "cannot load");
}

// Version 3's batch entry points: ModelHandle::evalBatch and pdfBatch make one call per batch,
// with the values the single calls give.
TEST(PluginLibrary, BatchEntryPointsAreCalledOncePerBatchAndAgreeWithSingleCalls) {
    const std::string path = plugin("batch");
    auto library = PluginLibrary::open(path);
    const ModelEntry m = library->models().front();
    const ModelHandle h = m.create(m.findPreset("typical")->values);
    // The plugin's own counter, through a second handle to the same loaded library.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
    ASSERT_NE(handle, nullptr);
    auto calls = reinterpret_cast<int (*)()>(::dlsym(handle, "test_plugin_batch_calls"));
    ASSERT_NE(calls, nullptr);
    std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs;
    for (int k = 0; k < 100; ++k) {
        const double t = 0.015 * k;
        pairs.push_back({normalize(Vec3<double>{std::sin(t), 0.2, std::cos(t)}), normalize(Vec3<double>{-0.3, 0.1, 0.9})});
    }
    const int before = calls();
    const std::vector<Rgb<double>> f = h.evalBatch(pairs);
    const std::vector<double> p = h.pdfBatch(pairs);
    EXPECT_EQ(calls(), before + 2) << "one call for each batch";
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        EXPECT_EQ(f[k].g, h.eval(pairs[k].first, pairs[k].second).g);
        EXPECT_EQ(p[k], h.pdf(pairs[k].first, pairs[k].second));
    }
    ::dlclose(handle);
}

TEST(PluginLibrary, AVersionTwoPluginLoadsWithoutBatchEntryPoints) {
    auto library = PluginLibrary::open(plugin("v2"));
    const ModelEntry m = library->models().front();
    EXPECT_EQ(m.info.name, "test-lambert");
    const ModelHandle h = m.create(m.findPreset("typical")->values);
    const std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs = {{{0, 0, 1}, {0, 0.6, 0.8}}};
    EXPECT_EQ(h.evalBatch(pairs).front().g, h.eval(pairs[0].first, pairs[0].second).g);
}

}  // namespace
}  // namespace shadecheck
