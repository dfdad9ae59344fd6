// Model parameters: the declared schema (name, kind, range, default) and a set of values.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "models/rgb.h"

namespace shadecheck {

enum class ParameterKind { Scalar, Color };

// One declared parameter. Ranges are closed: [min, max] per channel.
struct ParameterSpec {
    std::string name;
    ParameterKind kind = ParameterKind::Scalar;
    double min = 0.0;
    double max = 1.0;
    Rgb<double> defaultValue{0.0};
    std::string description;
};

// The shortest digits that read back to the same double ("0.1", "1e-300"); "nan" for NaN.
std::string shortestNumber(double v);

// Bad input: a parameter that is unknown, missing, malformed or outside its declared range.
// The message names the parameter and the value.
class ParameterError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Named values; a scalar is stored as a grey colour.
class ParameterSet {
public:
    struct Entry {
        std::string name;
        Rgb<double> value;
        ParameterKind kind;
    };

    ParameterSet() = default;

    static ParameterSet defaults(const std::vector<ParameterSpec>& schema);

    ParameterSet& set(std::string_view name, double value);
    ParameterSet& set(std::string_view name, Rgb<double> value);

    bool has(std::string_view name) const;
    double scalar(std::string_view name) const;
    Rgb<double> color(std::string_view name) const;
    const std::vector<Entry>& entries() const { return entries_; }

    // "alpha=0.25 kd=0.8,0.6,0.4", with shortest round-trip digits so parsing it back is exact.
    std::string toString() const;

    // Applies one "name=value" or "name=r,g,b" assignment (the CLI's --param form).
    void assign(std::string_view assignment);

    bool operator==(const ParameterSet&) const;

private:
    Entry* find(std::string_view name);
    const Entry* find(std::string_view name) const;
    std::vector<Entry> entries_;
};

// Throws ParameterError unless `values` holds exactly the schema's parameters, each finite and
// inside its range.
void validateParameters(const std::vector<ParameterSpec>& schema, const ParameterSet& values);

// Starts from the schema's defaults and applies the assignments, then validates.
ParameterSet makeParameters(const std::vector<ParameterSpec>& schema,
                            const std::vector<std::string>& assignments);

}  // namespace shadecheck
