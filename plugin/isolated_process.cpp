#include "plugin/isolated_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "io/write_all.h"

extern char** environ;

namespace shadecheck {
namespace {

constexpr int kCallRecordFd = 3;
constexpr int kProtocolFd = 4;
constexpr const char* kProtocolVariable = "SHADECHECK_PROTOCOL_FD";
constexpr std::size_t kKeptErrorBytes = 64 * 1024;

struct Fd {
    int fd = -1;
    Fd() = default;
    explicit Fd(int f) : fd(f) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() { reset(); }
    void reset() {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
};

}  // namespace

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

std::string describeCall(const PluginCallRecord& call) {
    if (call.calls == 0) return "before any call into the plugin";
    std::ostringstream out;
    out.precision(17);
    std::string f = call.function;
    const double* a = call.arguments;
    if (f == "eval" || f == "pdf") {
        out << f << "(wi=(" << a[0] << ", " << a[1] << ", " << a[2] << "), wo=(" << a[3] << ", " << a[4] << ", " << a[5]
            << "))";
    } else if (f == "sample") {
        out << "sample(wo=(" << a[0] << ", " << a[1] << ", " << a[2] << "), u=(" << a[3] << ", " << a[4]
            << "), uLobe=" << a[5] << ")";
    } else {
        out << f << "()";
    }
    out << ", call " << call.calls;
    return out.str();
}

std::string ChildOutcome::describe() const {
    switch (kind) {
        case Kind::Exited: return "exited with " + std::to_string(exitCode);
        case Kind::Signaled: return "killed by " + describeSignal(signal) + " in " + describeCall(lastCall);
        case Kind::TimedOut:
            return "did not finish within the time limit (a hang or an endless loop) in " + describeCall(lastCall);
        case Kind::SpawnFailed: return "could not be started: " + errorOutput;
    }
    return "?";
}

namespace {

std::vector<std::string> nonEmptyLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(line);
    return lines;
}

}  // namespace

std::vector<std::string> ChildOutcome::outputLines() const { return nonEmptyLines(output); }

std::vector<std::string> ChildOutcome::protocolLines() const { return nonEmptyLines(protocol); }

std::string ChildOutcome::errorTail(std::size_t count) const {
    const auto lines = nonEmptyLines(errorOutput);
    std::string tail;
    for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
        tail += (tail.empty() ? "" : "\n") + lines[i];
    return tail;
}

void writeProtocolLine(std::string_view line) {
    const char* fdText = std::getenv(kProtocolVariable);
    const int fd = fdText ? std::atoi(fdText) : STDOUT_FILENO;
    if (!fdText) std::fflush(stdout);
    std::string text(line);
    text.push_back('\n');
    if (const int error = writeAll(fd, text); error != 0)
        throw std::runtime_error(std::string("writing to the parent: ") + std::strerror(error));
}

PluginCallRecord* sharedCallRecordFromEnvironment() {
    const char* fdText = std::getenv("SHADECHECK_CALL_RECORD_FD");
    if (!fdText) return nullptr;
    int fd = std::atoi(fdText);
    void* p = ::mmap(nullptr, sizeof(PluginCallRecord), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    return p == MAP_FAILED ? nullptr : static_cast<PluginCallRecord*>(p);
}

ChildOutcome runIsolated(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
    ChildOutcome outcome;
    auto start = std::chrono::steady_clock::now();

    Fd record(::memfd_create("shadecheck-call-record", 0));
    if (record.fd < 0 || ::ftruncate(record.fd, sizeof(PluginCallRecord)) != 0) {
        outcome.errorOutput = std::string("memfd_create: ") + std::strerror(errno);
        return outcome;
    }
    void* shared = ::mmap(nullptr, sizeof(PluginCallRecord), PROT_READ | PROT_WRITE, MAP_SHARED, record.fd, 0);
    if (shared == MAP_FAILED) {
        outcome.errorOutput = std::string("mmap: ") + std::strerror(errno);
        return outcome;
    }
    std::memset(shared, 0, sizeof(PluginCallRecord));

    int outPipe[2], errPipe[2], protocolPipe[2];
    if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0 || ::pipe2(protocolPipe, O_CLOEXEC) != 0) {
        ::munmap(shared, sizeof(PluginCallRecord));
        outcome.errorOutput = std::string("pipe: ") + std::strerror(errno);
        return outcome;
    }
    Fd outRead(outPipe[0]), outWrite(outPipe[1]), errRead(errPipe[0]), errWrite(errPipe[1]);
    Fd protocolRead(protocolPipe[0]), protocolWrite(protocolPipe[1]);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, outWrite.fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, errWrite.fd, STDERR_FILENO);
    posix_spawn_file_actions_adddup2(&actions, record.fd, kCallRecordFd);
    posix_spawn_file_actions_adddup2(&actions, protocolWrite.fd, kProtocolFd);
    // Its own process group, so that whatever it forks is killed with it.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);

    std::vector<std::string> env;
    std::string asanOptions;
    for (char** e = environ; *e; ++e) {
        if (std::strncmp(*e, "SHADECHECK_CALL_RECORD_FD=", 26) == 0) continue;
        if (std::strncmp(*e, "SHADECHECK_PROTOCOL_FD=", 23) == 0) continue;
        if (std::strncmp(*e, "ASAN_OPTIONS=", 13) == 0) {
            asanOptions = *e + 13;
            continue;
        }
        env.emplace_back(*e);
    }
    env.push_back("SHADECHECK_CALL_RECORD_FD=" + std::to_string(kCallRecordFd));
    env.push_back(std::string(kProtocolVariable) + "=" + std::to_string(kProtocolFd));
    // In a sanitizer build the child would turn a fatal signal into its own report and exit 1;
    // let the signal through so the parent sees what the plugin did. Ignored without ASan.
    env.push_back("ASAN_OPTIONS=" + (asanOptions.empty() ? std::string() : asanOptions + ":") +
                  "handle_segv=0:handle_abort=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0");
    std::vector<char*> envp, args;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> argvCopy = argv;
    for (auto& a : argvCopy) args.push_back(a.data());
    args.push_back(nullptr);

    pid_t pid = 0;
    int spawned = ::posix_spawn(&pid, args[0], &actions, &attributes, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    outWrite.reset();
    errWrite.reset();
    protocolWrite.reset();
    if (spawned != 0) {
        ::munmap(shared, sizeof(PluginCallRecord));
        outcome.errorOutput = argv[0] + ": " + std::strerror(spawned);
        return outcome;
    }

    // Read the three pipes until they close or the time runs out. When the child itself has
    // exited, its process group is killed: what it forked must not outlive it, nor hold the
    // pipes open. The child is reaped only after that (WNOWAIT), so its PID, which names the
    // group, cannot meanwhile be given to another process.
    auto deadline = start + timeout;
    bool timedOut = false, exited = false;
    int status = 0;
    char buffer[65536];
    struct Source {
        Fd* fd;
        std::string* sink;
        bool bounded;
    };
    const Source sources[] = {{&outRead, &outcome.output, true},
                              {&errRead, &outcome.errorOutput, true},
                              {&protocolRead, &outcome.protocol, false}};
    while (outRead.fd >= 0 || errRead.fd >= 0 || protocolRead.fd >= 0) {
        siginfo_t info{};
        if (!exited && ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
            info.si_pid == pid) {
            exited = true;
            ::kill(-pid, SIGKILL);
        }
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            timedOut = !exited;
            break;
        }
        pollfd fds[3];
        const Source* polled[3];
        int n = 0;
        for (const Source& source : sources)
            if (source.fd->fd >= 0) {
                polled[n] = &source;
                fds[n++] = {source.fd->fd, POLLIN, 0};
            }
        int ready = ::poll(fds, static_cast<nfds_t>(n), static_cast<int>(std::min<long long>(left.count(), 100)));
        if (ready < 0 && errno != EINTR) break;
        for (int i = 0; i < n; ++i) {
            if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            ssize_t got = ::read(fds[i].fd, buffer, sizeof buffer);
            if (got <= 0) {
                polled[i]->fd->reset();
                continue;
            }
            std::string& sink = *polled[i]->sink;
            sink.append(buffer, static_cast<std::size_t>(got));
            if (polled[i]->bounded && sink.size() > 2 * kKeptErrorBytes) sink.erase(0, sink.size() - kKeptErrorBytes);
        }
    }
    ::kill(-pid, SIGKILL);  // on a timeout the child too; otherwise anything it left behind
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::memcpy(&outcome.lastCall, shared, sizeof(PluginCallRecord));
    outcome.lastCall.function[sizeof outcome.lastCall.function - 1] = '\0';
    ::munmap(shared, sizeof(PluginCallRecord));
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timedOut) {
        outcome.kind = ChildOutcome::Kind::TimedOut;
    } else if (WIFSIGNALED(status)) {
        outcome.kind = ChildOutcome::Kind::Signaled;
        outcome.signal = WTERMSIG(status);
    } else {
        outcome.kind = ChildOutcome::Kind::Exited;
        outcome.exitCode = WEXITSTATUS(status);
    }
    return outcome;
}

}  // namespace shadecheck
