// Names that go into report lines, file names and reproduce commands must be printable: a newline
// there forges a line of the report, an escape sequence repaints the terminal.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace shadecheck {

// The byte offset of the first control character (below 0x20, or DEL) in `text`, if any.
inline std::optional<std::size_t> firstControlCharacter(std::string_view text) {
    for (std::size_t k = 0; k < text.size(); ++k)
        if (static_cast<unsigned char>(text[k]) < 0x20 || text[k] == 0x7f) return k;
    return std::nullopt;
}

}  // namespace shadecheck
