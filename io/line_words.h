// The words of one line of a text input (a mesh, a BRDF Explorer file), and a token as an error
// message shows it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadecheck {

// Space, tab, and the '\r' of a CRLF file (and \v, \f) separate words; '\n' ends the line.
constexpr bool isLineSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The whitespace-separated words of `line`.
inline std::vector<std::string_view> lineWords(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t k = 0;
    while (k < line.size()) {
        while (k < line.size() && isLineSpace(line[k])) ++k;
        const std::size_t begin = k;
        while (k < line.size() && !isLineSpace(line[k])) ++k;
        if (k > begin) out.push_back(line.substr(begin, k - begin));
    }
    return out;
}

// `token` quoted, cut to 40 characters and "..." if longer: 'abc', 'xxxx...'.
inline std::string quotedToken(std::string_view token) {
    // Built by appending: GCC 12 at -O3 reports a false -Wrestrict on "'" + text + "'".
    std::string text = "'";
    text.append(token.substr(0, 40)).append(token.size() > 40 ? "...'" : "'");
    return text;
}

}  // namespace shadecheck
