#include "io/atomic_file.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>

namespace shadecheck {
namespace {

std::string readAll(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

class AtomicFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("shadecheck-atomic-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
    auto target = dir_ / "report.json";
    writeFileAtomically(target, "old");
    writeFileAtomically(target, "new contents");
    EXPECT_EQ(readAll(target), "new contents");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
    EXPECT_EQ(files, 1);
}

TEST_F(AtomicFile, FailureNamesThePathAndKeepsTheOldFile) {
    auto target = dir_ / "report.json";
    writeFileAtomically(target, "good");
    // A folder that does not exist, or a file where the folder goes: refused as bad usage (exit 2)
    // before anything is staged, naming the output and the folder.
    auto impossible = dir_ / "missing-dir" / "report.json";
    try {
        writeFileAtomically(impossible, "x");
        ADD_FAILURE() << "no error";
    } catch (const FileWriteError& e) {
        EXPECT_EQ(exitCodeOf(e), 2) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot write '" + impossible.string() + "': the folder '" +
                                             (dir_ / "missing-dir").string() + "' does not exist"),
                  std::string::npos)
            << e.what();
    }
    try {
        writeFileAtomically(target / "inside.json", "x");
        ADD_FAILURE() << "no error";
    } catch (const FileWriteError& e) {
        EXPECT_EQ(exitCodeOf(e), 2) << e.what();
        EXPECT_NE(std::string(e.what()).find("'" + target.string() + "' is a file, not a folder"), std::string::npos)
            << e.what();
    }
    // Renaming onto a non-empty directory fails after the temporary was written: the temporary
    // is removed and nothing else changes.
    std::filesystem::create_directories(dir_ / "busy" / "inside");
    EXPECT_THROW(writeFileAtomically(dir_ / "busy", "x"), FileWriteError);
    EXPECT_EQ(readAll(target), "good");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
    EXPECT_EQ(files, 2) << "report.json and busy/, no temporary left behind";
}

int entriesIn(const std::filesystem::path& dir) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

TEST_F(AtomicFile, AStagedFileKeepsTheExtensionAndGetsTheUsualMode) {
    const mode_t previousMask = ::umask(022);
    const auto target = dir_ / "image.exr";
    std::filesystem::path seen;
    replaceAtomically(target, Replaced::File, [&](const std::filesystem::path& staging) {
        seen = staging;
        std::ofstream(staging) << "pixels";
    });
    ::umask(previousMask);
    EXPECT_EQ(seen.extension(), ".exr") << seen;
    EXPECT_EQ(seen.parent_path(), dir_) << "staged beside the target, so the rename stays in one file system";
    EXPECT_EQ(readAll(target), "pixels");
    EXPECT_EQ(std::filesystem::status(target).permissions(), std::filesystem::perms(0644));
    EXPECT_EQ(entriesIn(dir_), 1);
}

TEST_F(AtomicFile, AFolderIsReplacedWholeAndNothingIsLeftBeside) {
    const auto target = dir_ / "report";
    auto writeFolder = [](const std::string& text) {
        return [text](const std::filesystem::path& staging) {
            std::filesystem::create_directories(staging / "images");
            std::ofstream(staging / "index.html") << text;
            std::ofstream(staging / "images" / "a.png") << text;
        };
    };
    replaceAtomically(target, Replaced::Folder, writeFolder("first"));
    std::ofstream(target / "stale.txt") << "from the first run";
    replaceAtomically(target, Replaced::Folder, writeFolder("second"));
    EXPECT_EQ(readAll(target / "index.html"), "second");
    EXPECT_EQ(readAll(target / "images" / "a.png"), "second");
    EXPECT_FALSE(std::filesystem::exists(target / "stale.txt")) << "the folder is replaced, not merged";
    EXPECT_EQ(entriesIn(dir_), 1) << "no staging folder and no old folder left beside it";
}

TEST_F(AtomicFile, AFailingWriterLeavesTheOldFolderAndNoStaging) {
    const auto target = dir_ / "report";
    replaceAtomically(target, Replaced::Folder, [](const std::filesystem::path& staging) {
        std::ofstream(staging / "index.html") << "good";
    });
    EXPECT_THROW(replaceAtomically(target, Replaced::Folder,
                                   [](const std::filesystem::path& staging) {
                                       std::ofstream(staging / "index.html") << "half";
                                       throw std::runtime_error("asset missing");
                                   }),
                 std::runtime_error);
    EXPECT_EQ(readAll(target / "index.html"), "good");
    EXPECT_EQ(entriesIn(dir_), 1);
}

// The OutputRefused a call throws, or "" when it throws nothing.
template <typename Call>
std::string refusalOf(Call&& call) {
    try {
        call();
    } catch (const OutputRefused& e) {
        return e.what();
    }
    return "";
}

TEST_F(AtomicFile, NeverReplacesASymlinkADeviceOrAFifoAndSaysWhatItIs) {
    const auto real = dir_ / "real.json";
    writeFileAtomically(real, "user data");
    std::filesystem::create_symlink(real, dir_ / "link.json");
    ASSERT_EQ(::mkfifo((dir_ / "pipe.json").c_str(), 0600), 0);
    std::filesystem::create_directories(dir_ / "folder.json");
    for (const auto& [name, kind] : {std::pair{"link.json", "a symbolic link"}, std::pair{"pipe.json", "a FIFO"},
                                     std::pair{"folder.json", "a folder"}}) {
        const std::string message = refusalOf([&] { writeFileAtomically(dir_ / name, "report"); });
        EXPECT_NE(message.find((dir_ / name).string()), std::string::npos) << message;
        EXPECT_NE(message.find(kind), std::string::npos) << message;
    }
    EXPECT_TRUE(std::filesystem::is_symlink(dir_ / "link.json"));
    EXPECT_EQ(readAll(real), "user data");
    EXPECT_TRUE(std::filesystem::is_fifo(dir_ / "pipe.json"));
    EXPECT_EQ(refusalOf([] { checkReplaceable("/dev/null", Replaced::File); }).find("a character device") == std::string::npos,
              false);
    EXPECT_EQ(entriesIn(dir_), 4) << "no temporary left behind";
}

TEST_F(AtomicFile, ReplacesOnlyFoldersItWroteOrEmptyOnes) {
    const auto users = dir_ / "photos";
    std::filesystem::create_directories(users);
    std::ofstream(users / "holiday.jpg") << "irreplaceable";
    auto fill = [](const std::filesystem::path& staging) { std::ofstream(staging / "index.html") << "report"; };
    const std::string message = refusalOf([&] { replaceAtomically(users, Replaced::Folder, fill); });
    EXPECT_NE(message.find("shadecheck did not write this folder"), std::string::npos) << message;
    EXPECT_EQ(readAll(users / "holiday.jpg"), "irreplaceable");
    std::ofstream(dir_ / "notes.txt") << "a file";
    EXPECT_NE(refusalOf([&] { replaceAtomically(dir_ / "notes.txt", Replaced::Folder, fill); }).find("it is a file"),
              std::string::npos);
    std::filesystem::create_directories(dir_ / "empty");
    replaceAtomically(dir_ / "empty", Replaced::Folder, fill);  // an empty folder holds nothing to lose
    EXPECT_TRUE(std::filesystem::exists(dir_ / "empty" / kWrittenByShadecheck));
    replaceAtomically(dir_ / "empty", Replaced::Folder, fill);  // and now it is shadecheck's
    EXPECT_EQ(readAll(dir_ / "empty" / "index.html"), "report");
}

// A PID that no process has: a child that has exited and been reaped.
long deadPid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

TEST_F(AtomicFile, ALaterRunRestoresOrRemovesWhatAKilledSwapLeft) {
    const auto target = dir_ / "rep";
    const std::string dead = std::to_string(deadPid());
    // Killed between the two renames: the report exists only moved aside (the earlier writer's
    // names had no random suffix), with a half-staged new one beside it.
    std::filesystem::create_directories(dir_ / (".rep.old-" + dead));
    std::ofstream(dir_ / (".rep.old-" + dead) / "index.html") << "the earlier report";
    std::filesystem::create_directories(dir_ / (".rep.tmp-" + dead + "-abcdef"));
    std::ofstream(dir_ / (".report.tmp-" + dead + "-abcdef.json")) << "half a file";
    std::ofstream(dir_ / ".rep.tmp-notapid") << "not ours: a name the writer never makes";
    EXPECT_THROW(replaceAtomically(target, Replaced::Folder,
                                   [](const std::filesystem::path&) { throw std::runtime_error("interrupted again"); }),
                 std::runtime_error);
    EXPECT_EQ(readAll(target / "index.html"), "the earlier report") << "the moved-aside report is put back";
    EXPECT_FALSE(std::filesystem::exists(dir_ / (".rep.tmp-" + dead + "-abcdef")));
    EXPECT_TRUE(std::filesystem::exists(dir_ / (".report.tmp-" + dead + "-abcdef.json")))
        << "another target's staging is left to that target's writer";
    writeFileAtomically(dir_ / "report.json", "{}");
    EXPECT_FALSE(std::filesystem::exists(dir_ / (".report.tmp-" + dead + "-abcdef.json")));
    EXPECT_TRUE(std::filesystem::exists(dir_ / ".rep.tmp-notapid"));
}

TEST_F(AtomicFile, AnOutputThatIsOrHoldsAnInputIsRefused) {
    const auto input = dir_ / "shards" / "shard-1.json";
    std::filesystem::create_directories(input.parent_path());
    std::ofstream(input) << "{}";
    EXPECT_NE(refusalOf([&] { checkNotAnInput(dir_ / "shards" / ".." / "shards" / "shard-1.json", {input}); })
                  .find("it is this run's input"),
              std::string::npos);
    EXPECT_NE(refusalOf([&] { checkNotAnInput(dir_ / "shards", {input}); }).find("it holds this run's input"),
              std::string::npos);
    EXPECT_EQ(refusalOf([&] { checkNotAnInput(dir_ / "elsewhere", {input}); }), "");
    std::filesystem::create_directories(dir_ / "shards-2");
    EXPECT_EQ(refusalOf([&] { checkNotAnInput(dir_ / "shards-2", {input}); }), "") << "a name that only starts alike";
}

// A reader that keeps opening the file while it is replaced never finds it missing or short:
// rename(2) swaps the name in one step. A writer that removed the old file first, or wrote in
// place, opens a window of microseconds per write, and this many writes against a reader that
// keeps reading find it.
TEST_F(AtomicFile, AReaderNeverFindsTheFileMissingOrShortWhileItIsReplaced) {
    constexpr int kWrites = 400;
    constexpr std::size_t kSize = 4096;
    const auto target = dir_ / "report.json";
    writeFileAtomically(target, std::string(kSize, 'a'));
    std::atomic<bool> done{false};
    int reads = 0, missing = 0, short_ = 0;
    std::thread reader([&] {
        char buffer[2 * kSize];
        while (!done.load()) {
            const int fd = ::open(target.c_str(), O_RDONLY);
            if (fd < 0) {
                ++missing;
                continue;
            }
            std::size_t total = 0;
            for (ssize_t n; (n = ::read(fd, buffer + total, sizeof buffer - total)) > 0;) total += std::size_t(n);
            ::close(fd);
            if (total != kSize) ++short_;
            ++reads;
        }
    });
    for (int i = 0; i < kWrites; ++i) writeFileAtomically(target, std::string(kSize, i % 2 ? 'a' : 'b'));
    done = true;
    reader.join();
    EXPECT_GT(reads, 0) << "the reader never ran, so the test showed nothing";
    EXPECT_EQ(missing, 0) << "the file was missing " << missing << " times in " << reads + missing << " opens";
    EXPECT_EQ(short_, 0) << "the file was short " << short_ << " times in " << reads << " reads";
}

}  // namespace
}  // namespace shadecheck
