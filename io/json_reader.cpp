#include "io/json_reader.h"

#include <cmath>
#include <sstream>

#include "io/json_duplicate_keys.h"

namespace shadecheck {
namespace {

using nlohmann::json;

std::string formatValue(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line L, column C: ...";
// the tag means nothing to a user.
std::string withoutLibraryTag(const std::string& what) {
    const std::size_t tag = what.find("] ");
    return tag == std::string::npos ? what : what.substr(tag + 2);
}

}  // namespace

std::string jsonPointerToken(std::string_view key) {
    std::string token;
    for (char c : key) {
        if (c == '~')
            token += "~0";
        else if (c == '/')
            token += "~1";
        else
            token += c;
    }
    return token;
}

json parseJsonDocument(std::string_view text, const std::string& source) {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw JsonInputError(source + ": not valid JSON: the file is empty");
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;  // e.byte counts from 1
        const std::string what = withoutLibraryTag(e.what());
        const bool truncated = offset >= text.size() || what.find("unexpected end of input") != std::string::npos;
        throw JsonInputError(source + ": not valid JSON at byte " + std::to_string(offset) + " of " +
                             std::to_string(text.size()) + (truncated ? " (the file ends early: truncated?)" : "") +
                             ": " + what);
    } catch (const json::exception& e) {  // out_of_range for a number such as 1e999
        throw JsonInputError(source + ": not valid JSON: " + withoutLibraryTag(e.what()));
    }
    if (const auto duplicate = firstDuplicateKey(text))
        throw JsonInputError(source + ": " + *duplicate + kDuplicateKeyProblem);
    return document;
}

void JsonNode::fail(const std::string& problem) const {
    throw JsonInputError(source_ + ": " + pointer() + ": " + problem);
}

JsonNode JsonNode::at(std::string_view key) const {
    requireObject();
    const auto it = value_.find(key);
    if (it == value_.end()) fail("missing required key '" + std::string(key) + "'");
    return {*it, pointer_ + "/" + jsonPointerToken(key), source_};
}

JsonNode JsonNode::at(std::size_t index) const {
    if (index >= arraySize())
        fail("expected at least " + std::to_string(index + 1) + " items, got " + shortDump(value_));
    return {value_[index], pointer_ + "/" + std::to_string(index), source_};
}

void JsonNode::requireObject() const {
    if (!value_.is_object()) fail("expected an object, got " + shortDump(value_));
}

void JsonNode::requireObject(std::initializer_list<const char*> allowed) const {
    requireObject();
    for (const auto& item : value_.items()) {
        bool known = false;
        for (const char* key : allowed) known = known || item.key() == key;
        if (known) continue;
        std::string list;
        for (const char* key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
        JsonNode(item.value(), pointer_ + "/" + jsonPointerToken(item.key()), source_)
            .fail("unknown key '" + item.key() + "' (allowed here: " + list + ")");
    }
}

std::size_t JsonNode::arraySize() const {
    if (!value_.is_array()) fail("expected an array, got " + shortDump(value_));
    return value_.size();
}

double JsonNode::number() const {
    if (!value_.is_number()) fail("expected a number, got " + shortDump(value_));
    const double v = value_.get<double>();
    if (!std::isfinite(v)) fail("value is not finite");
    return v;
}

double JsonNode::numberIn(double lo, double hi, bool loOpen, bool hiOpen) const {
    const double v = number();
    const bool below = loOpen ? !(v > lo) : !(v >= lo);
    const bool above = hiOpen ? !(v < hi) : !(v <= hi);
    if (below || above)
        fail("value " + formatValue(v) + " out of range " + (loOpen ? "(" : "[") + formatValue(lo) + ", " +
             formatValue(hi) + (hiOpen ? ")" : "]"));
    return v;
}

double JsonNode::numberOrNonFinite() const {
    if (value_.is_number()) return value_.get<double>();
    if (value_ == "nan") return std::nan("");
    if (value_ == "inf") return HUGE_VAL;
    if (value_ == "-inf") return -HUGE_VAL;
    fail("expected a number, got " + shortDump(value_));
}

long long JsonNode::integerIn(long long lo, long long hi) const {
    if (!value_.is_number_integer()) fail("expected an integer, got " + shortDump(value_));
    const bool aboveHi =
        value_.is_number_unsigned() && (hi < 0 || value_.get<std::uint64_t>() > static_cast<std::uint64_t>(hi));
    const long long v = value_.get<long long>();
    if (aboveHi || v < lo || v > hi) {
        std::ostringstream problem;
        problem << "value " << (aboveHi ? std::to_string(value_.get<std::uint64_t>()) : std::to_string(v))
                << " out of range [" << lo << ", " << hi << "]";
        fail(problem.str());
    }
    return v;
}

std::uint64_t JsonNode::unsignedInteger() const {
    if (!value_.is_number_unsigned()) fail("expected a non-negative integer, got " + shortDump(value_));
    return value_.get<std::uint64_t>();
}

bool JsonNode::boolean() const {
    if (!value_.is_boolean()) fail("expected true or false, got " + shortDump(value_));
    return value_.get<bool>();
}

std::string JsonNode::string() const {
    if (!value_.is_string()) fail("expected a string, got " + shortDump(value_));
    return value_.get<std::string>();
}

std::string JsonNode::shortDump(const json& value) {
    if (value.is_structured()) {
        for (const auto& item : value)
            if (item.is_structured())
                return value.is_array() ? "an array of " + std::to_string(value.size()) + " items"
                                        : "an object of " + std::to_string(value.size()) + " keys";
    }
    std::string text = value.dump();
    return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

}  // namespace shadecheck
