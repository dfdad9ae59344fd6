// Replacing a file or a folder so that an interrupted run never leaves a half-written one over a
// good one: the new content is staged under a hidden name beside the target, flushed to disk and
// renamed into place, with SIGINT, SIGTERM and SIGHUP held off meanwhile. Every writer of the
// project (reports, images, scenes, baselines, measured tables) goes through here.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/exit_status.h"

namespace shadecheck {

class FileWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An output shadecheck will not replace, whatever the user asked: a symbolic link, a device, FIFO
// or socket, a file where a folder goes (or the reverse), a folder shadecheck did not write, or
// one of the run's own inputs. Bad usage: exit code 2 (exitCodeOf).
class OutputRefused : public FileWriteError, public BadInput {
public:
    using FileWriteError::FileWriteError;
};

// 2 when the output was refused, 3 when the system failed the write.
inline int exitCodeOf(const FileWriteError& e) { return dynamic_cast<const OutputRefused*>(&e) ? 2 : 3; }

enum class Replaced { File, Folder };

// The file every folder written by replaceAtomically holds; a folder without it (and not empty)
// is the user's, and is never replaced.
inline constexpr const char* kWrittenByShadecheck = ".written-by-shadecheck";

// Throws OutputRefused when `target` exists and is not what a replacement of this kind may
// replace: a file is replaced only if it is a regular file, a folder only if it is empty or holds
// kWrittenByShadecheck; and when a file's folder does not exist. Commands call it for every output before any work, so a refusal costs
// nothing; replaceAtomically checks again.
void checkReplaceable(const std::filesystem::path& target, Replaced kind);

// Throws OutputRefused when an output is one of the inputs (the same file, by device and inode) or
// a folder output holds one (replacing it would delete the input).
void checkNotAnInput(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

// Calls `write(staging)` to build the new file (or folder, which `write` fills; it exists and is
// empty) at a hidden path beside `target`, then renames it over `target`. A staged file keeps
// the target's extension, for writers that choose the format by it. The result has the user's
// usual mode (umask applied). A folder is swapped in: the old one is moved aside until the new one
// is in place, then removed; its parent is created if missing.
//
// Throws FileWriteError naming `target` and the system error; whatever `write` throws passes
// through. Either way the staged copy is removed and `target` is as it was. Refuses (checkReplaceable)
// what it may not replace. What a killed earlier replacement of `target` left beside it is cleaned
// up first: its staging removed, and a folder moved aside but never replaced put back. A signal that arrives
// meanwhile cancels the replacement before the rename (the old content stays, the process then
// ends by the signal) or waits for the rename to finish.
void replaceAtomically(const std::filesystem::path& target, Replaced kind,
                       const std::function<void(const std::filesystem::path& staging)>& write);

// replaceAtomically for a file holding `contents`.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace shadecheck
