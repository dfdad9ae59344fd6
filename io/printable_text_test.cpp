#include "io/printable_text.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(PrintableText, FindsC0C1SeparatorsAndBidirectionalControlsAndPassesOtherText) {
    EXPECT_FALSE(firstControlCharacter("plain name, with punctuation: (a/b) = 1.5").has_value());
    EXPECT_FALSE(firstControlCharacter("Gr\u00fc\u00dfe \u00e9t\u00e9 \u65e5\u672c \u2014 \u2603").has_value())
        << "letters and symbols beyond ASCII are printable";
    const auto expect = [](std::string_view text, std::size_t offset, char32_t codePoint, const std::string& shown) {
        const auto found = firstControlCharacter(text);
        ASSERT_TRUE(found.has_value()) << text;
        EXPECT_EQ(found->offset, offset) << text;
        EXPECT_EQ(found->codePoint, codePoint) << text;
        EXPECT_EQ(found->describe(), shown);
    };
    expect("two\nlines", 3, 10, "10");
    expect("\x1b[31mred", 0, 27, "27");
    expect("del\x7f", 3, 127, "127");
    expect("csi\u009b31m", 3, 0x9b, "155 (U+009B)");
    expect("next\u0085line", 4, 0x85, "133 (U+0085)");
    expect("abc\u202edcba", 3, 0x202e, "8238 (U+202E)");
    expect("ab\u202acd", 2, 0x202a, "8234 (U+202A)");
    expect("x\u2066y\u2069", 1, 0x2066, "8294 (U+2066)");
    expect("x\u2069", 1, 0x2069, "8297 (U+2069)");
    expect("a\u2028b", 1, 0x2028, "8232 (U+2028)");
    EXPECT_FALSE(firstControlCharacter("\u2027\u202f\u2065\u206a").has_value()) << "neighbours of the controls are not";
}

}  // namespace
}  // namespace shadecheck
