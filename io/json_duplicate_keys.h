// Finding a key given twice in one JSON object. JSON parsers keep one of the two silently (the
// last, for nlohmann::json), so a scene or a report with a repeated key would be read as
// something its author did not write; every reader refuses it instead, naming the place.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadecheck {

// The JSON Pointer ("/lights/2/color") of the first key that repeats one before it in the same
// object, or nullopt when there is none (or the text is not valid JSON: the parse reports that).
std::optional<std::string> firstDuplicateKey(std::string_view text);

// What every reader says after the pointer of a duplicate key.
inline constexpr const char* kDuplicateKeyProblem = ": the key is given twice in one object (only one could be read)";

}  // namespace shadecheck
