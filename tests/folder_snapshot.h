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

// Every entry under `dir`, by path relative to it: a file's bytes, or "(folder)".
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        files[std::filesystem::relative(entry.path(), dir).string()] =
            entry.is_regular_file() ? readBytes(entry.path()) : "(folder)";
    return files;
}

}  // namespace shadecheck::test
