#include "models/parameters.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace shadecheck {
namespace {

double parseNumber(std::string_view text, std::string_view name) {
    double value = 0.0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || end != last) {
        // from_chars rejects "inf"/"nan" spellings we want to diagnose as out of range, not as
        // malformed; accept them here so validateParameters names the real problem.
        if (text == "nan" || text == "NaN") return std::nan("");
        if (text == "inf" || text == "+inf") return HUGE_VAL;
        if (text == "-inf") return -HUGE_VAL;
        throw ParameterError("parameter '" + std::string(name) + "': '" + std::string(text) +
                             "' is not a number");
    }
    return value;
}

}  // namespace

std::string shortestNumber(double v) {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

ParameterSet ParameterSet::defaults(const std::vector<ParameterSpec>& schema) {
    ParameterSet set;
    for (const auto& spec : schema) set.entries_.push_back({spec.name, spec.defaultValue, spec.kind});
    return set;
}

ParameterSet::Entry* ParameterSet::find(std::string_view name) {
    for (auto& e : entries_)
        if (e.name == name) return &e;
    return nullptr;
}

const ParameterSet::Entry* ParameterSet::find(std::string_view name) const {
    for (const auto& e : entries_)
        if (e.name == name) return &e;
    return nullptr;
}

ParameterSet& ParameterSet::set(std::string_view name, double value) {
    if (Entry* e = find(name)) {
        e->value = Rgb<double>(value);
    } else {
        entries_.push_back({std::string(name), Rgb<double>(value), ParameterKind::Scalar});
    }
    return *this;
}

ParameterSet& ParameterSet::set(std::string_view name, Rgb<double> value) {
    if (Entry* e = find(name)) {
        e->value = value;
    } else {
        entries_.push_back({std::string(name), value, ParameterKind::Color});
    }
    return *this;
}

bool ParameterSet::has(std::string_view name) const { return find(name) != nullptr; }

double ParameterSet::scalar(std::string_view name) const {
    const Entry* e = find(name);
    if (!e) throw ParameterError("parameter '" + std::string(name) + "' is missing");
    return e->value.r;
}

Rgb<double> ParameterSet::color(std::string_view name) const {
    const Entry* e = find(name);
    if (!e) throw ParameterError("parameter '" + std::string(name) + "' is missing");
    return e->value;
}

std::string ParameterSet::toString() const {
    std::string out;
    for (const auto& e : entries_) {
        if (!out.empty()) out += ' ';
        out += e.name + '=';
        if (e.kind == ParameterKind::Scalar) {
            out += shortestNumber(e.value.r);
        } else {
            out += shortestNumber(e.value.r) + ',' + shortestNumber(e.value.g) + ',' +
                   shortestNumber(e.value.b);
        }
    }
    return out;
}

void ParameterSet::assign(std::string_view assignment) {
    auto eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw ParameterError("parameter assignment '" + std::string(assignment) +
                             "' is not of the form name=value or name=r,g,b");
    std::string_view name = assignment.substr(0, eq);
    std::string_view rest = assignment.substr(eq + 1);
    std::vector<double> numbers;
    while (true) {
        auto comma = rest.find(',');
        numbers.push_back(parseNumber(rest.substr(0, comma), name));
        if (comma == std::string_view::npos) break;
        rest = rest.substr(comma + 1);
    }
    const Entry* existing = find(name);
    bool isColor = existing ? existing->kind == ParameterKind::Color : numbers.size() == 3;
    if (numbers.size() == 1) {
        if (isColor) set(name, Rgb<double>(numbers[0]));
        else set(name, numbers[0]);
    } else if (numbers.size() == 3 && isColor) {
        set(name, Rgb<double>(numbers[0], numbers[1], numbers[2]));
    } else {
        throw ParameterError("parameter '" + std::string(name) + "': expected " +
                             (isColor ? "one value or three (r,g,b)" : "one value") + ", got " +
                             std::to_string(numbers.size()));
    }
}

bool ParameterSet::operator==(const ParameterSet& o) const {
    if (entries_.size() != o.entries_.size()) return false;
    for (const auto& e : entries_) {
        const Entry* other = o.find(e.name);
        if (!other || other->kind != e.kind || other->value.r != e.value.r ||
            other->value.g != e.value.g || other->value.b != e.value.b)
            return false;
    }
    return true;
}

void validateParameters(const std::vector<ParameterSpec>& schema, const ParameterSet& values) {
    for (const auto& e : values.entries()) {
        bool known = false;
        for (const auto& spec : schema) known = known || spec.name == e.name;
        if (!known) {
            std::string names;
            for (const auto& spec : schema) names += (names.empty() ? "" : ", ") + spec.name;
            throw ParameterError("unknown parameter '" + e.name + "' (this model has: " + names +
                                 ")");
        }
    }
    for (const auto& spec : schema) {
        if (!values.has(spec.name)) throw ParameterError("parameter '" + spec.name + "' is missing");
        Rgb<double> v = values.color(spec.name);
        int channels = spec.kind == ParameterKind::Color ? 3 : 1;
        for (int c = 0; c < channels; ++c) {
            if (!std::isfinite(v[c]) || v[c] < spec.min || v[c] > spec.max) {
                std::ostringstream msg;
                msg << "parameter '" << spec.name << "'";
                if (channels == 3) msg << " channel " << "rgb"[c];
                msg << " = " << shortestNumber(v[c]) << " is outside its range [" << shortestNumber(spec.min)
                    << ", " << shortestNumber(spec.max) << "]";
                throw ParameterError(msg.str());
            }
        }
    }
}

ParameterSet makeParameters(const std::vector<ParameterSpec>& schema,
                            const std::vector<std::string>& assignments) {
    ParameterSet set = ParameterSet::defaults(schema);
    for (const auto& a : assignments) set.assign(a);
    validateParameters(schema, set);
    return set;
}

}  // namespace shadecheck
