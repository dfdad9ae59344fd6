// libFuzzer target: the MERL reader refuses any bytes with MerlFileError and never crashes,
// hangs, leaks or trips a sanitizer. The reader takes a path, so the bytes go to an in-memory
// file (memfd) read through /proc/self/fd.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "measured/merl_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const int fd = ::memfd_create("fuzz.binary", 0);
    if (fd < 0) std::abort();
    for (std::size_t done = 0; done < size;) {
        const ssize_t n = ::write(fd, data + done, size - done);
        if (n <= 0) std::abort();
        done += static_cast<std::size_t>(n);
    }
    try {
        shadecheck::readMerlFile("/proc/self/fd/" + std::to_string(fd));
    } catch (const shadecheck::MerlFileError&) {
        // the documented refusal; any other exception escapes and is reported as a crash
    }
    ::close(fd);
    return 0;
}
