// `shadecheck render` and `shadecheck compare` as a user runs them.
#include <gtest/gtest.h>

#include <fstream>

#include "cli/cli_test_support.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using test::runShadecheck;
using SceneCommands = test::CommandTest;

const fs::path kScene = fs::path(SHADECHECK_REFERENCES_DIR) / "01_diffuse_sphere";

TEST_F(SceneCommands, RenderWritesTheImageAtTheAskedSize) {
    const fs::path png = dir_ / "sphere.png";
    ChildOutcome run = runShadecheck({"render", (kScene / "scene.json").string(), png.string(), "--size", "48", "32"});
    ASSERT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    std::ifstream in(png, std::ios::binary);
    unsigned char header[24] = {};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    ASSERT_TRUE(in) << "no PNG written";
    // PNG signature, then the IHDR chunk: big-endian width at byte 16, height at byte 20.
    EXPECT_EQ(header[1], 'P');
    EXPECT_EQ((header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19], 48);
    EXPECT_EQ((header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23], 32);
}

TEST_F(SceneCommands, RenderOfAMissingSceneIsBadInputNamingIt) {
    ChildOutcome run = runShadecheck({"render", (dir_ / "none.json").string(), (dir_ / "x.png").string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.errorOutput.find("none.json"), std::string::npos) << run.errorOutput;
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
    ChildOutcome help = runShadecheck({"render", "--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.output.find("Example: shadecheck render"), std::string::npos) << help.output;
}

// A folder is a reference scene (whose scene.pov and povray.exr only the regeneration script
// writes) when it holds scene.json and povray.exr; a user's folder holding a scene.json alone
// may take its scene.pov.
TEST_F(SceneCommands, ExportBesideAUsersSceneIsAllowedAndIntoAReferenceIsRefused) {
    fs::copy_file(kScene / "scene.json", dir_ / "scene.json");
    const auto exportTo = [&](const fs::path& pov) {
        return runIsolated({SHADECHECK_SCENE_EXE, "export", (dir_ / "scene.json").string(), pov.string()},
                           std::chrono::seconds(60));
    };
    ChildOutcome beside = exportTo(dir_ / "scene.pov");
    EXPECT_EQ(beside.exitCode, 0) << beside.errorOutput;
    EXPECT_TRUE(fs::is_regular_file(dir_ / "scene.pov"));
    fs::copy_file(kScene / "povray.exr", dir_ / "povray.exr");
    ChildOutcome reference = exportTo(dir_ / "scene.pov");
    EXPECT_EQ(reference.exitCode, 2);
    EXPECT_NE(reference.errorOutput.find("refusing to overwrite the reference file"), std::string::npos)
        << reference.errorOutput;
}

TEST_F(SceneCommands, CompareOneReferenceSceneWritesItsVerdict) {
    const fs::path json = dir_ / "compare.json", junit = dir_ / "compare.xml";
    ChildOutcome run = runShadecheck({"compare", kScene.string(), "--json", json.string(), "--junit", junit.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    const auto results = readJsonReport(json).results;
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].validator, "povray-reference");
    EXPECT_EQ(results[0].model, "scene:01_diffuse_sphere");
    EXPECT_EQ(results[0].verdict, Verdict::Pass) << results[0].message;
    EXPECT_TRUE(fs::exists(junit));
}

TEST_F(SceneCommands, CompareAgainstAWrongRenderFails) {
    // Our render of one scene is not POV-Ray's render of another of the same size: the comparison must fail.
    const fs::path other = fs::path(SHADECHECK_REFERENCES_DIR) / "03_ambient_emission_box" / "povray.exr";
    ChildOutcome run = runShadecheck({"compare", (kScene / "scene.json").string(), "--reference-image", other.string()});
    EXPECT_EQ(run.exitCode, 1) << run.output << run.errorOutput;
    EXPECT_NE(run.output.find("FAIL"), std::string::npos) << run.output;
}

// A PNG is written sRGB-encoded and read back decoded, so our own PNG render compares with our
// render (the 8-bit quantization stays within the scene's threshold); an EXR is linear both ways.
TEST_F(SceneCommands, OurOwnPngAndExrRendersPassAgainstOurRender) {
    for (const char* extension : {".png", ".exr"}) {
        const fs::path image = dir_ / (std::string("sphere") + extension);
        ASSERT_EQ(runShadecheck({"render", (kScene / "scene.json").string(), image.string()}).exitCode, 0) << extension;
        ChildOutcome run = runShadecheck({"compare", (kScene / "scene.json").string(), "--reference-image", image.string()});
        EXPECT_EQ(run.exitCode, 0) << extension << ": " << run.output << run.errorOutput;
    }
}

TEST_F(SceneCommands, CompareWithoutAPovrayRenderIsBadInput) {
    fs::copy_file(kScene / "scene.json", dir_ / "scene.json");
    ChildOutcome run = runShadecheck({"compare", dir_.string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.errorOutput.find("no POV-Ray render beside it"), std::string::npos) << run.errorOutput;
    ChildOutcome missing = runShadecheck({"compare", (dir_ / "nowhere").string()});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.errorOutput.find("nowhere"), std::string::npos) << missing.errorOutput;
    ChildOutcome two = runShadecheck({"compare", kScene.string(), kScene.string(), "--reference-image",
                                      (kScene / "povray.exr").string()});
    EXPECT_EQ(two.exitCode, 2);
    EXPECT_NE(two.errorOutput.find("--reference-image needs exactly one scene"), std::string::npos) << two.errorOutput;
}

}  // namespace
}  // namespace shadecheck
