#include "runner/shard.h"

#include <charconv>
#include <cstdlib>

namespace shadecheck::runner {
namespace {

std::optional<int> parseInt(std::string_view text) {
    int value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

}  // namespace

std::optional<Shard> parseShard(std::string_view text, std::string& error) {
    auto slash = text.find('/');
    auto i = slash == std::string_view::npos ? std::nullopt : parseInt(text.substr(0, slash));
    auto n = slash == std::string_view::npos ? std::nullopt : parseInt(text.substr(slash + 1));
    if (!i || !n || *n < 1 || *i < 1 || *i > *n) {
        error = "--shard: '" + std::string(text) + "' is not i/n with 1 <= i <= n";
        return std::nullopt;
    }
    return Shard{*i - 1, *n};
}

std::optional<Shard> resolveShard(const std::string& option, std::string& error) {
    if (!option.empty()) return parseShard(option, error);
    const char* index = std::getenv("GTEST_SHARD_INDEX");
    const char* total = std::getenv("GTEST_TOTAL_SHARDS");
    if (!index && !total) return Shard{};
    auto i = index ? parseInt(index) : std::nullopt;
    auto n = total ? parseInt(total) : std::nullopt;
    if (!i || !n || *n < 1 || *i < 0 || *i >= *n) {
        error = std::string("GTEST_SHARD_INDEX=") + (index ? index : "(unset)") + " and GTEST_TOTAL_SHARDS=" +
                (total ? total : "(unset)") + " do not name a shard (0 <= index < total)";
        return std::nullopt;
    }
    return Shard{*i, *n};
}

}  // namespace shadecheck::runner
