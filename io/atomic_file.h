// Replacing a file or a folder so that an interrupted run never leaves a half-written one over a
// good one: the new content is staged under a hidden name beside the target, flushed to disk and
// renamed into place, with SIGINT, SIGTERM and SIGHUP held off meanwhile. Every writer of the
// project (reports, images, scenes, baselines, measured tables) goes through here.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string_view>

namespace shadecheck {

class FileWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Replaced { File, Folder };

// Calls `write(staging)` to build the new file (or folder, which `write` fills; it exists and is
// empty) at a hidden path beside `target`, then renames it over `target`. A staged file keeps
// the target's extension, for writers that choose the format by it. The result has the user's
// usual mode (umask applied). A folder is swapped in: the old one is moved aside until the new one
// is in place, then removed; its parent is created if missing.
//
// Throws FileWriteError naming `target` and the system error; whatever `write` throws passes
// through. Either way the staged copy is removed and `target` is as it was. A signal that arrives
// meanwhile cancels the replacement before the rename (the old content stays, the process then
// ends by the signal) or waits for the rename to finish.
void replaceAtomically(const std::filesystem::path& target, Replaced kind,
                       const std::function<void(const std::filesystem::path& staging)>& write);

// replaceAtomically for a file holding `contents`.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace shadecheck
