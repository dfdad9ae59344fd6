// Reading a JSON input (a scene, a report, reference values, a trade document) with one message
// style: every error names the file, the JSON Pointer (RFC 6901) of the value and the problem,
// e.g. "scene.json: /lights/0/color: expected a number or [r, g, b], got "red"".
#pragma once

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/exit_status.h"

namespace shadecheck {

// Bad input in a JSON file. Each reader rethrows it as its own error type (SceneError, ...), so
// its callers catch one type per format.
class JsonInputError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// Parses `text` read from `source`. Throws JsonInputError for an empty text, text that is not
// JSON (with the byte offset, the parser's line and column, and a note when it ends early), a
// number out of double's range, and a key given twice in one object (io/json_duplicate_keys.h).
nlohmann::json parseJsonDocument(std::string_view text, const std::string& source);

// A key as a JSON Pointer reference token (RFC 6901 §3): "~" written "~0", "/" written "~1".
std::string jsonPointerToken(std::string_view key);

// A value of a parsed document and where it is; the accessors check its type and fail naming it.
// Refers to the document, which must outlive it.
class JsonNode {
public:
    JsonNode(const nlohmann::json& root, std::string source) : value_(root), source_(std::move(source)) {}

    const nlohmann::json& value() const { return value_; }
    // The JSON Pointer of the value; "/" for the root.
    std::string pointer() const { return pointer_.empty() ? "/" : pointer_; }

    // Throws JsonInputError "SOURCE: POINTER: problem".
    [[noreturn]] void fail(const std::string& problem) const;

    // Whether this is an object holding `key`.
    bool has(std::string_view key) const { return value_.is_object() && value_.contains(key); }
    // The member `key` of this object: fails when this is not an object or lacks it.
    JsonNode at(std::string_view key) const;
    // Element `index` of this array: fails when this is not an array or is shorter.
    JsonNode at(std::size_t index) const;

    // This is an object holding `key`.
    void requireKey(std::string_view key) const { at(key); }
    // This is an object (whose keys are all among `allowed`, when given).
    void requireObject() const;
    void requireObject(std::initializer_list<const char*> allowed) const;
    // This is an array; its length.
    std::size_t arraySize() const;

    double number() const;  // a finite number
    // A number in [lo, hi], open at an end when its flag says so.
    double numberIn(double lo, double hi, bool loOpen = false, bool hiOpen = false) const;
    // A number, or the strings "nan", "inf" and "-inf" that shadecheck writes for figures JSON
    // cannot hold.
    double numberOrNonFinite() const;
    long long integerIn(long long lo, long long hi) const;
    std::uint64_t unsignedInteger() const;
    bool boolean() const;
    std::string string() const;

    // A value as it appears in a message, cut short. A structured value is dumped only when its
    // items are scalars: dump() recurses, and a deeply nested value must not exhaust the stack.
    static std::string shortDump(const nlohmann::json& value);

private:
    JsonNode(const nlohmann::json& value, std::string pointer, std::string source)
        : value_(value), pointer_(std::move(pointer)), source_(std::move(source)) {}

    const nlohmann::json& value_;
    std::string pointer_;  // "" for the root
    std::string source_;
};

}  // namespace shadecheck
