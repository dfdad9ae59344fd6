// The POV-Ray exporter and the MERL writer go through io/atomic_file.h: they replace a file
// whole and leave no temporary file, and a write that cannot complete leaves the previous file
// (or folder) as it was and names the path.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "measured/merl_file.h"
#include "render/povray_export.h"
#include "render/scene.h"
#include "tests/folder_snapshot.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using shadecheck::test::readBytes;

std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

// A 2×3×4 table: 24 bins, three planes, every value distinct.
MerlBrdf smallTable() {
    std::vector<double> stored(3 * 24);
    for (std::size_t k = 0; k < stored.size(); ++k) stored[k] = 0.01 * static_cast<double>(k);
    return MerlBrdf({2, 3, 4}, std::move(stored));
}

class AtomicWriters : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadecheck-atomic-writers-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(AtomicWriters, PovrayExportReplacesTheFileAndLeavesNoTemporary) {
    const render::Scene scene = render::loadScene(fs::path(SHADECHECK_REFERENCES_DIR) / "01_diffuse_sphere" / "scene.json");
    std::ofstream(dir_ / "scene.pov") << "an older, longer export that must be replaced entirely\n\n\n\n\n";
    render::writePovray(scene, dir_ / "scene.pov");
    EXPECT_EQ(readBytes(dir_ / "scene.pov"), render::toPovray(scene));
    EXPECT_EQ(names(dir_), std::vector<std::string>{"scene.pov"});
}

TEST_F(AtomicWriters, PovrayExportThatCannotFinishNamesThePathAndKeepsWhatWasThere) {
    const render::Scene scene = render::loadScene(fs::path(SHADECHECK_REFERENCES_DIR) / "01_diffuse_sphere" / "scene.json");
    // A folder in the way: the rename fails after the temporary file is written.
    fs::create_directories(dir_ / "scene.pov" / "inside");
    try {
        render::writePovray(scene, dir_ / "scene.pov");
        ADD_FAILURE() << "wrote over a folder";
    } catch (const FileWriteError& e) {
        EXPECT_NE(std::string(e.what()).find((dir_ / "scene.pov").string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_directory(dir_ / "scene.pov" / "inside"));
    EXPECT_EQ(names(dir_), std::vector<std::string>{"scene.pov"});
    EXPECT_THROW(render::writePovray(scene, dir_ / "no-such-folder" / "scene.pov"), FileWriteError);
}

TEST_F(AtomicWriters, MerlWriterReplacesTheFileAndLeavesNoTemporary) {
    const MerlBrdf table = smallTable();
    std::ofstream(dir_ / "table.binary") << std::string(4096, 'x');
    writeMerlFile(dir_ / "table.binary", table);
    EXPECT_EQ(fs::file_size(dir_ / "table.binary"), 12u + 8u * 3u * 24u);
    EXPECT_EQ(readMerlFile(dir_ / "table.binary").stored(), table.stored());
    EXPECT_EQ(names(dir_), std::vector<std::string>{"table.binary"});
}

TEST_F(AtomicWriters, MerlWriterThatCannotFinishNamesThePathAndKeepsWhatWasThere) {
    fs::create_directories(dir_ / "table.binary" / "inside");
    try {
        writeMerlFile(dir_ / "table.binary", smallTable());
        ADD_FAILURE() << "wrote over a folder";
    } catch (const FileWriteError& e) {  // refused: a folder is not a file to replace
        EXPECT_NE(std::string(e.what()).find((dir_ / "table.binary").string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_directory(dir_ / "table.binary" / "inside"));
    EXPECT_EQ(names(dir_), std::vector<std::string>{"table.binary"});
}

}  // namespace
}  // namespace shadecheck
