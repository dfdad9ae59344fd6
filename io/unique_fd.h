// A file descriptor closed when its owner goes: for descriptors whose close cannot fail in a way
// that matters (pipes, memory files), so that every early return closes them.
#pragma once

#include <unistd.h>

namespace shadecheck {

struct UniqueFd {
    int fd = -1;
    UniqueFd() = default;
    explicit UniqueFd(int f) : fd(f) {}
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
    ~UniqueFd() { reset(); }
    void reset() {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
};

}  // namespace shadecheck
