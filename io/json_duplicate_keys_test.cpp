#include "io/json_duplicate_keys.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(JsonDuplicateKeys, NamesTheFirstRepeatedKeyAsAJsonPointer) {
    EXPECT_EQ(firstDuplicateKey(R"({"a": 1, "b": 2, "a": 3})"), "/a");
    EXPECT_EQ(firstDuplicateKey(R"({"lights": [{"color": 1}, {}, {"color": 1, "color": 2}]})"), "/lights/2/color");
    EXPECT_EQ(firstDuplicateKey(R"({"x": {"y": [[0, {"z": 1, "z": 1}]]}})"), "/x/y/0/1/z");
    EXPECT_EQ(firstDuplicateKey(R"({"a/b": {"m~n": 1, "m~n": 2}})"), "/a~1b/m~0n") << "RFC 6901 escapes";
}

TEST(JsonDuplicateKeys, TheSameKeyInDifferentObjectsIsNoDuplicate) {
    EXPECT_EQ(firstDuplicateKey(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 3}, {"k": 4}]})"), std::nullopt);
    EXPECT_EQ(firstDuplicateKey(R"([1, 2, {"k": 1}])"), std::nullopt);
    EXPECT_EQ(firstDuplicateKey("{not json"), std::nullopt) << "the parse itself reports invalid JSON";
}

}  // namespace
}  // namespace shadecheck
