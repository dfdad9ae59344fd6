#include "plugin/plugin_library.h"

#include <gtest/gtest.h>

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
    expectLoadError(plugin("wrong_abi"), "plugin ABI version 99, but this shadecheck supports versions 1 and 2");
    expectLoadError(plugin("nonexistent"), "no such plugin library");
    expectLoadError(std::string(TEST_PLUGIN_DIR) + "/CMakeFiles", "cannot load");
}

}  // namespace
}  // namespace shadecheck
