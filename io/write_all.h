// Writing every byte to a file descriptor: retried after a short write or an interrupting signal.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <string_view>

namespace shadecheck {

// 0 when all of `bytes` reached `fd`, else the errno of the write that failed.
inline int writeAll(int fd, std::string_view bytes) {
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    return 0;
}

}  // namespace shadecheck
