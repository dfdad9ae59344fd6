#include "io/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "io/unique_fd.h"

extern char** environ;

namespace shadecheck {
namespace {

constexpr std::size_t kKeptOutputBytes = 64 * 1024;

std::vector<std::string> nonEmptyLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(line);
    return lines;
}

// Our environment with each of `replacements` ("NAME=value") in place of our NAME.
std::vector<std::string> childEnvironment(const std::vector<std::string>& replacements) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string_view entry(*e);
        const auto replaced = [&](const std::string& r) {
            const std::size_t equals = r.find('=');
            return entry.substr(0, entry.find('=') + 1) == std::string_view(r).substr(0, equals + 1);
        };
        if (std::none_of(replacements.begin(), replacements.end(), replaced)) env.emplace_back(entry);
    }
    env.insert(env.end(), replacements.begin(), replacements.end());
    return env;
}

std::vector<char*> pointersTo(std::vector<std::string>& strings) {
    std::vector<char*> pointers;
    for (auto& s : strings) pointers.push_back(s.data());
    pointers.push_back(nullptr);
    return pointers;
}

}  // namespace

std::vector<std::string> ChildExit::outputLines() const { return nonEmptyLines(output); }

std::vector<std::string> ChildExit::protocolLines() const { return nonEmptyLines(protocol); }

std::string ChildExit::errorTail(std::size_t count) const {
    const auto lines = nonEmptyLines(errorOutput);
    std::string tail;
    for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
        tail += (tail.empty() ? "" : "\n") + lines[i];
    return tail;
}

std::string ChildExit::describe() const {
    switch (kind) {
        case Kind::Exited: return "exited with " + std::to_string(exitCode);
        case Kind::Signaled: return "killed by " + describeSignal(signal);
        case Kind::TimedOut: return "did not finish within the time limit";
        case Kind::SpawnFailed: break;
    }
    return "could not be started: " + errorOutput;
}

int ChildExit::shellStatus() const {
    switch (kind) {
        case Kind::Exited: return exitCode;
        case Kind::Signaled: return 128 + signal;
        case Kind::TimedOut: return 124;
        case Kind::SpawnFailed: break;
    }
    return 127;
}

std::string describeSignal(int signal) {
    switch (signal) {
        case SIGSEGV: return "SIGSEGV (segmentation fault; a stack overflow ends this way too)";
        case SIGABRT: return "SIGABRT (abort)";
        case SIGFPE: return "SIGFPE (arithmetic exception)";
        case SIGILL: return "SIGILL (illegal instruction)";
        case SIGBUS: return "SIGBUS (bus error)";
        case SIGKILL: return "SIGKILL";
        default: return std::string("signal ") + std::to_string(signal) + " (" + strsignal(signal) + ")";
    }
}

ChildExit runChild(const ChildProcess& child) {
    ChildExit result;
    const auto start = std::chrono::steady_clock::now();

    int outPipe[2] = {-1, -1}, errPipe[2] = {-1, -1}, protocolPipe[2] = {-1, -1};
    const bool collected = child.output == ChildProcess::Output::Collected;
    const bool piped = (!collected || (::pipe2(outPipe, O_CLOEXEC) == 0 && ::pipe2(errPipe, O_CLOEXEC) == 0)) &&
                       (child.protocolDescriptor < 0 || ::pipe2(protocolPipe, O_CLOEXEC) == 0);
    UniqueFd outRead(outPipe[0]), outWrite(outPipe[1]), errRead(errPipe[0]), errWrite(errPipe[1]);
    UniqueFd protocolRead(protocolPipe[0]), protocolWrite(protocolPipe[1]);
    if (!piped) {
        result.errorOutput = std::string("pipe: ") + std::strerror(errno);
        return result;
    }

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (collected) {
        posix_spawn_file_actions_adddup2(&actions, outWrite.fd, STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(&actions, errWrite.fd, STDERR_FILENO);
    } else if (child.output == ChildProcess::Output::File) {
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, child.outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    for (const auto& [ours, its] : child.descriptors) posix_spawn_file_actions_adddup2(&actions, ours, its);
    if (child.protocolDescriptor >= 0) posix_spawn_file_actions_adddup2(&actions, protocolWrite.fd, child.protocolDescriptor);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    if (child.ownProcessGroup) {
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
        posix_spawnattr_setpgroup(&attributes, 0);
    }
    std::vector<std::string> env = childEnvironment(child.environment), argv = child.argv;
    std::vector<char*> envp = pointersTo(env), args = pointersTo(argv);
    pid_t pid = 0;
    const int spawned = ::posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    outWrite.reset();
    errWrite.reset();
    protocolWrite.reset();
    if (spawned != 0) {
        result.errorOutput = child.argv[0] + ": " + std::strerror(spawned);
        return result;
    }
    // Kills the child, and its group when it has one of its own.
    const auto killAll = [&] { ::kill(child.ownProcessGroup ? -pid : pid, SIGKILL); };

    // Read the pipes until they close and the child has exited, or the time runs out. When the
    // child itself has exited, its process group is killed: what it forked must not outlive it,
    // nor hold the pipes open. The child is reaped only after that (WNOWAIT), so its PID, which
    // names the group, cannot meanwhile be given to another process.
    const auto deadline = start + child.timeout;
    bool timedOut = false, exited = false;
    char buffer[65536];
    struct Source {
        UniqueFd* fd;
        std::string* sink;
        bool bounded;
    };
    const Source sources[] = {{&outRead, &result.output, true},
                              {&errRead, &result.errorOutput, true},
                              {&protocolRead, &result.protocol, false}};
    // Readable when the child exits (Linux 5.3); without it, the loop looks every 10 ms.
    UniqueFd exitNotice(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));
    const auto anyOpen = [&] { return outRead.fd >= 0 || errRead.fd >= 0 || protocolRead.fd >= 0; };
    while (!exited || anyOpen()) {
        siginfo_t info{};
        if (!exited && ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
            info.si_pid == pid) {
            exited = true;
            exitNotice.reset();
            if (child.ownProcessGroup) killAll();
            continue;
        }
        long long waitMs = -1;  // until a pipe or the exit notice is ready
        if (child.timeout.count() > 0) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) {
                timedOut = !exited;
                break;
            }
            waitMs = left.count();
        }
        if (!exited && exitNotice.fd < 0) waitMs = waitMs < 0 ? 10 : std::min<long long>(waitMs, 10);
        pollfd fds[4];
        const Source* polled[4] = {};
        int n = 0;
        for (const Source& source : sources)
            if (source.fd->fd >= 0) {
                polled[n] = &source;
                fds[n++] = {source.fd->fd, POLLIN, 0};
            }
        if (exitNotice.fd >= 0) fds[n++] = {exitNotice.fd, POLLIN, 0};
        const int ready = ::poll(fds, static_cast<nfds_t>(n), static_cast<int>(std::min<long long>(waitMs, 1 << 30)));
        if (ready < 0 && errno != EINTR) break;
        for (int i = 0; i < n; ++i) {
            if (!polled[i] || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            const ssize_t got = ::read(fds[i].fd, buffer, sizeof buffer);
            if (got <= 0) {
                polled[i]->fd->reset();
                continue;
            }
            std::string& sink = *polled[i]->sink;
            sink.append(buffer, static_cast<std::size_t>(got));
            if (polled[i]->bounded && sink.size() > 2 * kKeptOutputBytes) sink.erase(0, sink.size() - kKeptOutputBytes);
        }
    }
    if (timedOut || child.ownProcessGroup) killAll();  // on a timeout the child too; else what it left behind
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timedOut) {
        result.kind = ChildExit::Kind::TimedOut;
    } else if (WIFSIGNALED(status)) {
        result.kind = ChildExit::Kind::Signaled;
        result.signal = WTERMSIG(status);
    } else {
        result.kind = ChildExit::Kind::Exited;
        result.exitCode = WEXITSTATUS(status);
    }
    return result;
}

}  // namespace shadecheck
