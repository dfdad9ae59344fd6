// A file's bytes and a folder's files with their bytes: the robustness tests compare them before
// and after a run to show that nothing was created, removed or changed.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace shadecheck::test {

inline std::string readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

// Every entry under `dir`, by path relative to it: a file's bytes, "(folder)", or where a
// symbolic link points (never read through: a link to /dev/zero has no end).
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        std::string& value = files[std::filesystem::relative(entry.path(), dir).string()];
        if (entry.is_symlink()) value = "(link to " + std::filesystem::read_symlink(entry.path()).string() + ")";
        else if (entry.is_regular_file()) value = readBytes(entry.path());
        else value = entry.is_directory() ? "(folder)" : "(other)";
    }
    return files;
}

}  // namespace shadecheck::test
