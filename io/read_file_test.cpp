#include "io/read_file.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

namespace shadecheck {
namespace {

// The InputFileError readFileWhole throws, or "" when it reads.
std::string refusalOf(const std::filesystem::path& path, std::uintmax_t maxBytes = 1024) {
    try {
        readFileWhole(path, maxBytes);
    } catch (const InputFileError& e) {
        return e.what();
    }
    return "";
}

TEST(ReadFile, OnlyRegularFilesOfBoundedSizeAreRead) {
    const auto dir = std::filesystem::temp_directory_path() / ("shadecheck-read-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "scene.json") << "{}";
    EXPECT_EQ(readFileWhole(dir / "scene.json", 1024), "{}");
    // A FIFO would block the reader forever; a device like /dev/zero never ends.
    ASSERT_EQ(::mkfifo((dir / "pipe.json").c_str(), 0600), 0);
    EXPECT_NE(refusalOf(dir / "pipe.json").find("pipe.json: it is a FIFO, not a regular file"), std::string::npos);
    EXPECT_NE(refusalOf("/dev/zero").find("/dev/zero: it is a character device"), std::string::npos);
    EXPECT_NE(refusalOf(dir).find("it is a folder"), std::string::npos);
    EXPECT_NE(refusalOf(dir / "missing.json").find("missing.json: no such file"), std::string::npos);
    EXPECT_NE(refusalOf(dir / "scene.json", 1).find("scene.json: 2 bytes, more than the limit of 1"), std::string::npos);
    std::filesystem::create_symlink(dir / "scene.json", dir / "link.json");
    EXPECT_EQ(readFileWhole(dir / "link.json", 1024), "{}") << "a link to a regular file is read";
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
