#include "io/atomic_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace shadecheck {
namespace {

std::string readAll(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

class AtomicFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("shadecheck-atomic-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
    auto target = dir_ / "report.json";
    writeFileAtomically(target, "old");
    writeFileAtomically(target, "new contents");
    EXPECT_EQ(readAll(target), "new contents");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
    EXPECT_EQ(files, 1);
}

TEST_F(AtomicFile, FailureNamesThePathAndKeepsTheOldFile) {
    auto target = dir_ / "report.json";
    writeFileAtomically(target, "good");
    // A directory that does not exist: the temporary file cannot be created.
    auto impossible = dir_ / "missing-dir" / "report.json";
    try {
        writeFileAtomically(impossible, "x");
        ADD_FAILURE() << "no error";
    } catch (const FileWriteError& e) {
        EXPECT_NE(std::string(e.what()).find(impossible.string()), std::string::npos) << e.what();
    }
    // Renaming onto a non-empty directory fails after the temporary was written: the temporary
    // is removed and nothing else changes.
    std::filesystem::create_directories(dir_ / "busy" / "inside");
    EXPECT_THROW(writeFileAtomically(dir_ / "busy", "x"), FileWriteError);
    EXPECT_EQ(readAll(target), "good");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
    EXPECT_EQ(files, 2) << "report.json and busy/, no temporary left behind";
}

}  // namespace
}  // namespace shadecheck
