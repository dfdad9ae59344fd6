// Names that go into report lines, file names and reproduce commands must be printable: a newline
// there forges a line of the report, an escape sequence repaints the terminal, a bidirectional
// override shows the text in another order than it is ("Trojan Source", CVE-2021-42574).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace shadecheck {

struct ControlCharacter {
    std::size_t offset;  // of its first byte
    char32_t codePoint;

    // "10", or "155 (U+009B)" beyond ASCII.
    std::string describe() const {
        std::string text = std::to_string(static_cast<unsigned long>(codePoint));
        if (codePoint > 0x7f) {
            static constexpr char kHex[] = "0123456789ABCDEF";
            std::string hex;
            for (int shift = 12; shift >= 0; shift -= 4) hex.push_back(kHex[(codePoint >> shift) & 0xfu]);
            text += " (U+" + hex + ")";
        }
        return text;
    }
};

// The first control character of UTF-8 `text`, if any: C0 (below U+0020) and DEL; C1
// (U+0080–U+009F, which terminals read as escape introducers: U+009B is CSI); the line and
// paragraph separators (U+2028, U+2029, line breaks to some viewers); and the bidirectional
// embeddings, overrides and isolates (U+202A–U+202E, U+2066–U+2069).
inline std::optional<ControlCharacter> firstControlCharacter(std::string_view text) {
    const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
    for (std::size_t k = 0; k < text.size(); ++k) {
        const unsigned b = byte(k);
        if (b < 0x20 || b == 0x7f) return ControlCharacter{k, b};
        if (b == 0xc2 && byte(k + 1) >= 0x80 && byte(k + 1) <= 0x9f) return ControlCharacter{k, byte(k + 1)};
        if (b == 0xe2 && byte(k + 1) == 0x80 && byte(k + 2) >= 0xa8 && byte(k + 2) <= 0xae)
            return ControlCharacter{k, 0x2000u + (byte(k + 2) - 0x80u)};
        if (b == 0xe2 && byte(k + 1) == 0x81 && byte(k + 2) >= 0xa6 && byte(k + 2) <= 0xa9)
            return ControlCharacter{k, 0x2040u + (byte(k + 2) - 0x80u)};
    }
    return std::nullopt;
}

}  // namespace shadecheck
