#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "io/deferred_termination.h"
#include "io/write_all.h"

namespace fs = std::filesystem;

namespace shadecheck {
namespace {

[[noreturn]] void fail(const fs::path& target, const std::string& what, int error) {
    throw FileWriteError("cannot write '" + target.string() + "': " + what + ": " + std::strerror(error));
}

fs::path directoryOf(const fs::path& target) { return target.parent_path().empty() ? fs::path(".") : target.parent_path(); }

std::string describeType(fs::file_status st) {
    switch (st.type()) {
        case fs::file_type::symlink: return "a symbolic link";
        case fs::file_type::directory: return "a folder";
        case fs::file_type::regular: return "a file";
        case fs::file_type::character: return "a character device";
        case fs::file_type::block: return "a block device";
        case fs::file_type::fifo: return "a FIFO";
        case fs::file_type::socket: return "a socket";
        default: return "not a regular file";
    }
}

bool processAlive(long pid) {
    return pid == static_cast<long>(::getpid()) || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

// The PID in a staging or aside name "PREFIX<pid>" or "PREFIX<pid>-XXXXXX" (+ `ext`), the forms
// this writer and the earlier report writer used; nullopt for any other name.
std::optional<long> leftoverPid(const std::string& name, const std::string& prefix, const std::string& ext) {
    if (name.size() <= prefix.size() + ext.size() || name.rfind(prefix, 0) != 0) return std::nullopt;
    if (!ext.empty() && name.compare(name.size() - ext.size(), ext.size(), ext) != 0) return std::nullopt;
    const std::string rest = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    std::size_t digits = 0;
    while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
    if (digits == 0 || digits > 9) return std::nullopt;
    if (digits != rest.size() && !(rest[digits] == '-' && rest.size() == digits + 7)) return std::nullopt;
    return std::stol(rest.substr(0, digits));
}

// What a killed replacement of `target` left: staging of a dead process is removed; a folder moved
// aside by a dead process is put back if the target is missing (killed between the two renames),
// else removed (killed after the swap, before the clean-up).
void cleanUpAfterKilledRuns(const fs::path& target, Replaced kind) {
    const std::string ext = kind == Replaced::File ? target.extension().string() : std::string();
    const std::string stem = kind == Replaced::File ? target.stem().string() : target.filename().string();
    // Built by appending: GCC 12 at -O3 reports a false -Wrestrict on "." + name + suffix.
    std::string stagingPrefix = ".";
    stagingPrefix.append(stem).append(".tmp-");
    std::string asidePrefix = ".";
    asidePrefix.append(target.filename().string()).append(".old-");
    std::error_code error;
    std::vector<fs::path> staging, aside;
    for (const auto& entry : fs::directory_iterator(directoryOf(target), error)) {
        const std::string name = entry.path().filename().string();
        if (auto pid = leftoverPid(name, stagingPrefix, kind == Replaced::File ? ext : ""); pid && !processAlive(*pid))
            staging.push_back(entry.path());
        else if (auto oldPid = leftoverPid(name, asidePrefix, ""); kind == Replaced::Folder && oldPid && !processAlive(*oldPid))
            aside.push_back(entry.path());
    }
    std::error_code ignored;
    for (const auto& p : staging) fs::remove_all(p, ignored);
    std::sort(aside.begin(), aside.end(), [](const fs::path& a, const fs::path& b) {
        std::error_code e;
        return fs::last_write_time(a, e) > fs::last_write_time(b, e);
    });
    for (const auto& p : aside) {
        if (!fs::exists(fs::symlink_status(target, ignored)))
            fs::rename(p, target, ignored);
        else
            fs::remove_all(p, ignored);
    }
}

// ".NAME.tmp-PID-XXXXXX" beside the target (".STEM.tmp-PID-XXXXXX.EXT" for a file), made unique
// by mkstemps or mkdtemp. The PID tells a later run whose staging it was.
fs::path makeStaging(const fs::path& target, Replaced kind) {
    const std::string ext = kind == Replaced::File ? target.extension().string() : std::string();
    const std::string stem = kind == Replaced::File ? target.stem().string() : target.filename().string();
    // Built by appending: GCC 12 at -O3 reports a false -Wrestrict on "." + name + suffix.
    std::string pattern = directoryOf(target).string();
    pattern.append("/.").append(stem).append(".tmp-").append(std::to_string(::getpid())).append("-XXXXXX").append(ext);
    if (kind == Replaced::Folder) {
        if (::mkdtemp(pattern.data()) == nullptr) fail(target, "creating a staging folder", errno);
        return pattern;
    }
    const int fd = ::mkstemps(pattern.data(), static_cast<int>(ext.size()));
    if (fd < 0) fail(target, "creating a temporary file", errno);
    ::close(fd);
    return pattern;
}

// Readable by others like anything the user creates (mkstemps makes 0600, mkdtemp 0700).
void giveUsualMode(const fs::path& path, Replaced kind, const fs::path& target) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::chmod(path.c_str(), (kind == Replaced::File ? 0666 : 0777) & ~mask) != 0) fail(target, "setting the mode", errno);
}

void flushToDisk(const fs::path& path, const fs::path& target) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(target, "opening '" + path.string() + "' to flush it", errno);
    if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file system that cannot sync directories
        const int error = errno;
        ::close(fd);
        fail(target, "flushing '" + path.string() + "'", error);
    }
    ::close(fd);
}

void flushTree(const fs::path& staging, Replaced kind, const fs::path& target) {
    if (kind == Replaced::Folder)
        for (const auto& entry : fs::recursive_directory_iterator(staging))
            if (entry.is_regular_file() || entry.is_directory()) flushToDisk(entry.path(), target);
    flushToDisk(staging, target);
}

// Moves the old folder aside (onto an empty placeholder, which rename replaces), the new one in,
// then removes the old one. On failure the old folder is put back.
void swapFolder(const fs::path& staging, const fs::path& target) {
    std::string aside = directoryOf(target).string();
    aside.append("/.").append(target.filename().string()).append(".old-").append(std::to_string(::getpid())).append("-XXXXXX");
    if (::mkdtemp(aside.data()) == nullptr) fail(target, "creating a place for the old folder", errno);
    if (::rename(target.c_str(), aside.c_str()) != 0) {
        const int error = errno;
        ::rmdir(aside.c_str());
        fail(target, "moving the old folder aside", error);
    }
    if (::rename(staging.c_str(), target.c_str()) != 0) {
        const int error = errno;
        ::rename(aside.c_str(), target.c_str());
        fail(target, "moving the new folder into place", error);
    }
    std::error_code ignored;
    fs::remove_all(aside, ignored);
}

void writeWhole(const fs::path& path, std::string_view contents, const fs::path& target, bool create = false) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC | (create ? O_CREAT : 0), 0666);
    if (fd < 0) fail(target, "opening the temporary file", errno);
    if (const int error = writeAll(fd, contents); error != 0) {
        ::close(fd);
        fail(target, "writing", error);
    }
    if (::close(fd) != 0) fail(target, "writing", errno);
}

}  // namespace

void checkReplaceable(const fs::path& target, Replaced kind) {
    std::error_code error;
    if (kind == Replaced::File) {
        const fs::path folder = directoryOf(target);
        const fs::file_status parent = fs::status(folder, error);
        if (!fs::exists(parent))
            throw OutputRefused("cannot write '" + target.string() + "': the folder '" + folder.string() +
                                "' does not exist (create it first)");
        if (!fs::is_directory(parent))
            throw OutputRefused("cannot write '" + target.string() + "': '" + folder.string() + "' is " +
                                describeType(parent) + ", not a folder");
    }
    const fs::file_status st = fs::symlink_status(target, error);
    if (!fs::exists(st)) return;
    const std::string refusing = "refusing to replace '" + target.string() + "': ";
    if (kind == Replaced::File && !fs::is_regular_file(st))
        throw OutputRefused(refusing + "it is " + describeType(st) + "; shadecheck writes an output only as a new file or over "
                                                                     "a regular file it may replace (name another path)");
    if (kind == Replaced::Folder) {
        if (!fs::is_directory(st))
            throw OutputRefused(refusing + "it is " + describeType(st) + ", and a folder goes here (name another path)");
        if (!fs::is_empty(target, error) && !fs::exists(target / kWrittenByShadecheck, error))
            throw OutputRefused(refusing + "shadecheck did not write this folder (it has files and no " +
                                kWrittenByShadecheck + "); name a new folder, or remove this one yourself");
    }
}

void checkNotAnInput(const fs::path& output, const std::vector<fs::path>& inputs) {
    std::error_code error;
    if (!fs::exists(output, error)) return;
    const fs::path outputPath = fs::weakly_canonical(output, error);
    for (const fs::path& input : inputs) {
        if (input.empty()) continue;
        const bool same = fs::equivalent(output, input, error);
        const fs::path inputPath = fs::weakly_canonical(input, error);
        const auto [end, inside] = std::mismatch(outputPath.begin(), outputPath.end(), inputPath.begin(), inputPath.end());
        const bool holds = fs::is_directory(output, error) && end == outputPath.end() && inside != inputPath.end();
        if (same || holds)
            throw OutputRefused("refusing to write '" + output.string() + "': " + (same ? "it is" : "it holds") +
                                " this run's input '" + input.string() + "' (name another output)");
    }
}

void replaceAtomically(const fs::path& target, Replaced kind, const std::function<void(const fs::path& staging)>& write) {
    DeferredTermination deferred;
    checkReplaceable(target, kind);
    cleanUpAfterKilledRuns(target, kind);
    if (kind == Replaced::Folder) {
        std::error_code error;
        fs::create_directories(directoryOf(target), error);
        if (error) throw FileWriteError("cannot write '" + target.string() + "': creating its parent folder: " + error.message());
    }
    const fs::path staging = makeStaging(target, kind);
    try {
        write(staging);
        if (kind == Replaced::Folder) writeWhole(staging / kWrittenByShadecheck, "", target, true);
        giveUsualMode(staging, kind, target);
        flushTree(staging, kind, target);
        if (deferred.interrupted()) {  // the old content stays; the signal ends the process on return
            fs::remove_all(staging);
            return;
        }
        if (kind == Replaced::Folder && fs::exists(fs::symlink_status(target))) {
            swapFolder(staging, target);
        } else if (::rename(staging.c_str(), target.c_str()) != 0) {
            fail(target, kind == Replaced::File ? "renaming the temporary file into place" : "moving the new folder into place",
                 errno);
        }
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(staging, ignored);
        throw;
    }
    // The rename itself, on disk. Best effort: the replacement has happened, so a failure here
    // must not report it as not done.
    if (const int fd = ::open(directoryOf(target).c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

void writeFileAtomically(const fs::path& path, std::string_view contents) {
    replaceAtomically(path, Replaced::File, [&](const fs::path& staging) { writeWhole(staging, contents, path); });
}

}  // namespace shadecheck
