// Reading an input file whole, after checking that it is one: a regular file (not a FIFO that
// would block, a device that never ends, or a folder) of at most a stated size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/exit_status.h"

namespace shadecheck {

class InputFileError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// The bytes of `path`. Throws InputFileError naming the path and the reason (missing, not a
// regular file and what it is, larger than `maxBytes`, unreadable).
std::string readFileWhole(const std::filesystem::path& path, std::uintmax_t maxBytes);

}  // namespace shadecheck
