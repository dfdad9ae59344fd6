// The parameter map of a differential check: how a reference model's parameters follow from a
// candidate's ("alpha=roughness^2, eta=1.5"), in a small safe expression language.
//
// Grammar (whitespace ignored):
//   map        := assignment (',' assignment)*
//   assignment := name '=' expr                 name: a parameter of the reference model
//   expr       := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := ('-' | '+') unary | power
//   power      := primary ('^' unary)?          right-associative: -a^2 = -(a^2), a^b^c = a^(b^c)
//   primary    := number | name | 'sqrt' '(' expr ')' | '(' expr ')'
// A name inside an expression is a parameter of the candidate model. Colours evaluate per
// channel. Reference parameters the map does not assign take the candidate's parameter of the
// same name (identity) when there is one, else the reference's default.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "models/parameters.h"

namespace shadecheck {

// A map that does not parse, names an unknown parameter, or yields a value outside the
// reference's declared range. The message names the text, the column (1-based) or the
// parameter and the value.
class ParameterMapError : public ParameterError {
public:
    using ParameterError::ParameterError;
};

// One node of a parsed expression.
struct MapExpression {
    enum class Kind { Number, Name, Negate, Add, Subtract, Multiply, Divide, Power, Sqrt };
    Kind kind = Kind::Number;
    double number = 0.0;
    std::string name;
    std::size_t column = 0;  // 1-based, in the whole map text
    std::vector<MapExpression> operands;
};

struct MapAssignment {
    std::string target;  // reference parameter
    std::size_t column = 0;
    std::string text;    // the expression as written
    MapExpression expression;
};

// How one reference parameter got its value, for the report.
struct MappedParameter {
    std::string name;
    enum class Source { Mapped, SameName, Default } source = Source::Default;
    std::string expression;  // for Mapped
};

class ParameterMap {
public:
    ParameterMap() = default;  // the empty map: identity by name, defaults otherwise

    // Throws ParameterMapError naming the text and the column.
    static ParameterMap parse(std::string_view text);

    const std::string& text() const { return text_; }
    const std::vector<MapAssignment>& assignments() const { return assignments_; }

    // Where each reference parameter comes from. Throws ParameterMapError when an assignment
    // targets no reference parameter, one is assigned twice, or an expression names no candidate
    // parameter.
    std::vector<MappedParameter> resolve(const std::vector<ParameterSpec>& reference,
                                         const std::vector<ParameterSpec>& candidate) const;

    // The reference's values for one candidate setting. Throws ParameterMapError naming the
    // reference parameter, its value and the candidate setting when the value is not finite, is
    // outside the declared range, or is a colour with unequal channels for a scalar parameter.
    ParameterSet apply(const std::vector<ParameterSpec>& reference, const std::vector<ParameterSpec>& candidate,
                       const ParameterSet& candidateValues) const;

    // "alpha = roughness^2; eta = eta (same name); f0 = default 0.04 (not mapped)".
    std::string describe(const std::vector<ParameterSpec>& reference,
                         const std::vector<ParameterSpec>& candidate) const;

private:
    std::string text_;
    std::vector<MapAssignment> assignments_;
};

}  // namespace shadecheck
