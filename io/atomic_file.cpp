#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "io/deferred_termination.h"

namespace shadecheck {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int error) {
    throw FileWriteError("cannot write '" + path.string() + "': " + what + ": " + std::strerror(error));
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
    // SIGINT or SIGTERM from here on cancels the write (before the rename) or waits for it (after).
    DeferredTermination deferred;
    std::filesystem::path directory = path.parent_path().empty() ? "." : path.parent_path();
    // Built by appending: GCC 12 at -O3 reports a false -Wrestrict on "." + name + suffix.
    std::string pattern = directory.string();
    pattern.append("/.").append(path.filename().string()).append(".tmp.XXXXXX");
    int fd = ::mkstemp(pattern.data());
    if (fd < 0) fail(path, "creating a temporary file", errno);
    const char* data = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            int error = errno;
            ::close(fd);
            ::unlink(pattern.c_str());
            fail(path, "writing", error);
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    // Readable by others like any file the user creates (mkstemp makes it 0600).
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        int error = errno;
        ::unlink(pattern.c_str());
        fail(path, "flushing", error);
    }
    if (deferred.interrupted()) {  // the old file stays; the signal ends the process on return
        ::unlink(pattern.c_str());
        return;
    }
    if (::rename(pattern.c_str(), path.c_str()) != 0) {
        int error = errno;
        ::unlink(pattern.c_str());
        fail(path, "renaming the temporary file into place", error);
    }
}

}  // namespace shadecheck
