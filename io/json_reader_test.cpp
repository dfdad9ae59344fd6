#include "io/json_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace shadecheck {
namespace {

using nlohmann::json;

std::string errorOf(const std::function<void()>& read) {
    try {
        read();
    } catch (const JsonInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(JsonReader, MessagesNameTheFileAndTheJsonPointer) {
    const json doc = json::parse(R"({"lights": [{"color": "red"}], "a/b": {"c~d": true}})");
    const JsonNode root(doc, "scene.json");
    EXPECT_EQ(errorOf([&] { root.at("lights").at(0).at("color").number(); }),
              "scene.json: /lights/0/color: expected a number, got \"red\"");
    // RFC 6901 escapes '/' as ~1 and '~' as ~0.
    EXPECT_EQ(errorOf([&] { root.at("a/b").at("c~d").string(); }),
              "scene.json: /a~1b/c~0d: expected a string, got true");
    EXPECT_EQ(errorOf([&] { root.at("camera"); }), "scene.json: /: missing required key 'camera'");
    EXPECT_EQ(errorOf([&] { root.at("lights").at(3); }),
              "scene.json: /lights: expected at least 4 items, got an array of 1 items");
    EXPECT_EQ(errorOf([&] { root.at("lights").at("x"); }),
              "scene.json: /lights: expected an object, got an array of 1 items");
    EXPECT_EQ(errorOf([&] { root.at("a/b").at(0); }), "scene.json: /a~1b: expected an array, got {\"c~d\":true}");
    EXPECT_EQ(errorOf([&] { root.requireObject({"lights"}); }),
              "scene.json: /a~1b: unknown key 'a/b' (allowed here: lights)");
}

TEST(JsonReader, NumbersAreCheckedForTypeFinitenessAndRange) {
    const json doc =
        json::parse(R"({"x": 1.5, "n": -3, "big": 18446744073709551615, "s": "nan", "t": "inf", "u": "-inf"})");
    const JsonNode root(doc, "f.json");
    EXPECT_EQ(root.at("x").number(), 1.5);
    EXPECT_EQ(errorOf([&] { root.at("x").numberIn(0, 1); }), "f.json: /x: value 1.5 out of range [0, 1]");
    EXPECT_EQ(errorOf([&] { root.at("x").numberIn(1.5, 2, true); }), "f.json: /x: value 1.5 out of range (1.5, 2]");
    EXPECT_EQ(root.at("x").numberIn(1.5, 2), 1.5);
    EXPECT_EQ(errorOf([&] { root.at("x").integerIn(0, 9); }), "f.json: /x: expected an integer, got 1.5");
    EXPECT_EQ(root.at("n").integerIn(-5, 5), -3);
    EXPECT_EQ(errorOf([&] { root.at("n").integerIn(0, 5); }), "f.json: /n: value -3 out of range [0, 5]");
    EXPECT_EQ(errorOf([&] { root.at("big").integerIn(1, 8192); }),
              "f.json: /big: value 18446744073709551615 out of range [1, 8192]");
    EXPECT_EQ(errorOf([&] { root.at("n").unsignedInteger(); }), "f.json: /n: expected a non-negative integer, got -3");
    EXPECT_EQ(root.at("big").unsignedInteger(), 18446744073709551615ull);
    EXPECT_TRUE(std::isnan(root.at("s").numberOrNonFinite()));
    EXPECT_EQ(root.at("t").numberOrNonFinite(), HUGE_VAL);
    EXPECT_EQ(root.at("u").numberOrNonFinite(), -HUGE_VAL);
    EXPECT_EQ(errorOf([&] { root.at("s").number(); }), "f.json: /s: expected a number, got \"nan\"");
}

TEST(JsonReader, DocumentsThatAreNotJsonSayWhereAndWhy) {
    EXPECT_EQ(errorOf([] { parseJsonDocument(" \n", "r.json"); }), "r.json: not valid JSON: the file is empty");
    const std::string truncated = errorOf([] { parseJsonDocument(R"({"a": [1, 2)", "r.json"); });
    EXPECT_NE(truncated.find(
                  "r.json: not valid JSON at byte 11 of 11 (the file ends early: truncated?): parse error at line 1"),
              std::string::npos)
        << truncated;
    const std::string garbage = errorOf([] { parseJsonDocument("{\"a\": 1} x", "r.json"); });
    EXPECT_NE(garbage.find("not valid JSON at byte 9 of 10: "), std::string::npos) << garbage;
    EXPECT_EQ(garbage.find("json.exception"), std::string::npos) << "the library's tag is dropped: " << garbage;
    const std::string overflow = errorOf([] { parseJsonDocument(R"({"a": 1e999})", "r.json"); });
    EXPECT_NE(overflow.find("r.json: not valid JSON: "), std::string::npos) << overflow;
    EXPECT_NE(overflow.find("1e999"), std::string::npos) << overflow;
    EXPECT_EQ(errorOf([] { parseJsonDocument(R"({"a": {"b": 1, "b": 2}})", "r.json"); }),
              "r.json: /a/b: the key is given twice in one object (only one could be read)");
    EXPECT_EQ(errorOf([] { parseJsonDocument(R"({"a": 1})", "r.json"); }), "(no error)");
}

TEST(JsonReader, DeeplyNestedValuesAreDescribedWithoutRecursion) {
    json deep = json::array();
    for (int i = 0; i < 3; ++i) deep = json::array({deep});
    EXPECT_EQ(JsonNode::shortDump(deep), "an array of 1 items");
    EXPECT_EQ(JsonNode::shortDump(json::parse(R"({"k": {"a": 1}, "m": 2})")), "an object of 2 keys");
    EXPECT_EQ(JsonNode::shortDump(std::string(100, 'x')).size(), 40u);
}

}  // namespace
}  // namespace shadecheck
