#include "io/read_file.h"

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace shadecheck {

std::uintmax_t regularFileSize(const fs::path& path) {
    std::error_code error;
    const fs::file_status st = fs::status(path, error);  // follows symbolic links: reading one is fine
    if (!fs::exists(st)) throw InputFileError(path, "no such file");
    if (!fs::is_regular_file(st)) {
        const char* what = fs::is_directory(st)   ? "a folder"
                           : fs::is_fifo(st)      ? "a FIFO"
                           : fs::is_character_file(st) ? "a character device"
                           : fs::is_block_file(st)     ? "a block device"
                           : fs::is_socket(st)         ? "a socket"
                                                       : "neither";
        throw InputFileError(path, std::string("it is ") + what + ", not a regular file");
    }
    const std::uintmax_t bytes = fs::file_size(path, error);
    if (error) throw InputFileError(path, "cannot be read: " + error.message());
    return bytes;
}

std::string readFileWhole(const fs::path& path, std::uintmax_t maxBytes) {
    const std::uintmax_t bytes = regularFileSize(path);
    if (bytes > maxBytes)
        throw InputFileError(path, std::to_string(bytes) + " bytes, more than the limit of " + std::to_string(maxBytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputFileError(path, "cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputFileError(path, "cannot be read");
    return text.str();
}

}  // namespace shadecheck
