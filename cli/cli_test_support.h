// Running the built shadecheck command from a test, in a child process, with a scratch folder.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "plugin/isolated_process.h"

namespace shadecheck::test {

inline ChildOutcome runShadecheck(std::vector<std::string> args) {
    args.insert(args.begin(), SHADECHECK_EXE);
    return runIsolated(args, std::chrono::minutes(10));
}

// A fresh folder per test, removed afterwards.
class CommandTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("shadecheck-cmd-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

}  // namespace shadecheck::test
