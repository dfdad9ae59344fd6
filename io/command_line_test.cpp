#include "io/command_line.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace shadecheck {
namespace {

// What /bin/sh prints for `command`.
std::string shellOutput(const std::string& command) {
    FILE* pipe = ::popen(command.c_str(), "r");
    std::string out;
    char buffer[256];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    ::pclose(pipe);
    return out;
}

TEST(CommandLine, PlainWordsStayAsTheyAre) {
    EXPECT_EQ(CommandLine("shadecheck").arg("validate").option("--model", "cook-torrance-ggx").option("--seed", "42").text(),
              "shadecheck validate --model cook-torrance-ggx --seed 42");
    EXPECT_EQ(shellQuoted("/work/my_plugins/libmine.so"), "/work/my_plugins/libmine.so");
    EXPECT_EQ(CommandLine("x").optionIfGiven("--preset", "").text(), "x");
}

TEST(CommandLine, EveryWordReachesTheShellWhole) {
    const std::vector<std::string> words = {"my plugin.so", "it's", "a; echo injected", "$HOME", "`id`", "",
                                            "alpha=roughness^2, eta=1.5", "tab\there", "back\\slash", "*", "\"q\"", "-"};
    CommandLine line("printf");
    line.arg("[%s]\\n");
    std::string expected;
    for (const std::string& w : words) {
        line.arg(w);
        expected.append("[").append(w).append("]\n");
    }
    EXPECT_EQ(shellOutput(line.text()), expected) << line.text();
}

}  // namespace
}  // namespace shadecheck
