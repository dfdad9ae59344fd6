// Reading an input file whole, after checking that it is one: a regular file (not a FIFO that
// would block, a device that never ends, or a folder) of at most a stated size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/exit_status.h"

namespace shadecheck {

class InputFileError : public std::runtime_error, public BadInput {
public:
    InputFileError(const std::filesystem::path& path, std::string problem)
        : std::runtime_error(path.string() + ": " + problem), problem_(std::move(problem)) {}
    // The reason without the path: "it is a FIFO, not a regular file".
    const std::string& problem() const { return problem_; }

private:
    std::string problem_;
};

// The size of `path`, after checking that it exists and is a regular file (or a link to one).
// Throws InputFileError naming the path and the reason: "no such file", "it is a FIFO, not a
// regular file" (a folder, a character device such as /dev/zero, ...). Every reader calls it (or
// readFileWhole) before opening an input.
std::uintmax_t regularFileSize(const std::filesystem::path& path);

// The bytes of `path`. Throws InputFileError naming the path and the reason (missing, not a
// regular file and what it is, larger than `maxBytes`, unreadable).
std::string readFileWhole(const std::filesystem::path& path, std::uintmax_t maxBytes);

}  // namespace shadecheck
