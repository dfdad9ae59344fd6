// Writing a file so that an interrupted run never leaves a half-written file over a good one:
// write a temporary file beside the target, flush it to disk, then rename it into place.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace shadecheck {

class FileWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Replaces `path` with `contents` atomically (POSIX rename within one directory). Throws
// FileWriteError naming the path and the system error; the old file is then untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace shadecheck
