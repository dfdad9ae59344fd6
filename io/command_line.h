// A command line that can be pasted into a POSIX shell as it stands: the one way every reproduce
// line (validate, compare, the scene tool, plugins, the differential check) and every command the
// benchmarks start are built, so a path or a name with a space, a quote or `;` stays one word.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadecheck {

// `word` as one shell word: unchanged when it is made only of characters no shell treats
// specially (letters, digits and _ @ % + = : , . / -), otherwise in single quotes, each ' written
// as '\''. The empty word is ''.
inline std::string shellQuoted(std::string_view word) {
    auto plain = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               std::string_view("_@%+=:,./-").find(c) != std::string_view::npos;
    };
    bool safe = !word.empty();
    for (char c : word) safe = safe && plain(c);
    if (safe) return std::string(word);
    std::string quoted = "'";
    for (char c : word) quoted.append(c == '\'' ? "'\\''" : std::string(1, c));
    quoted.push_back('\'');
    return quoted;
}

// The words of a command (program first) as one line a shell runs as the same command.
inline std::string shellCommand(const std::vector<std::string>& words) {
    std::string line;
    for (const std::string& word : words) line.append(line.empty() ? "" : " ").append(shellQuoted(word));
    return line;
}

class CommandLine {
public:
    explicit CommandLine(std::string_view program) : text_(shellQuoted(program)) {}

    // One more word (an option name, a value, a positional argument).
    CommandLine& arg(std::string_view word) {
        text_.append(" ").append(shellQuoted(word));
        return *this;
    }
    // `name value`.
    CommandLine& option(std::string_view name, std::string_view value) { return arg(name).arg(value); }
    // `name value` when the value is not empty.
    CommandLine& optionIfGiven(std::string_view name, std::string_view value) {
        return value.empty() ? *this : option(name, value);
    }

    const std::string& text() const { return text_; }

private:
    std::string text_;
};

}  // namespace shadecheck
