#include "validators/parameter_map.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace shadecheck {
namespace {

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The most operators and parentheses one expression may nest (each level is a stack frame here
// and in the evaluation): real maps nest two or three; 10,000 would overflow the stack.
constexpr int kMaxNesting = 64;

// The longest map text: a map of every parameter of the largest model is a few hundred characters.
constexpr std::size_t kMaxMapText = 4096;

// Recursive descent over the whole map text; positions are offsets into it.
class Parser {
public:
    explicit Parser(std::string_view text) : text_(text) {}

    std::vector<MapAssignment> assignments() {
        std::vector<MapAssignment> out;
        skipSpace();
        if (atEnd()) fail("the map is empty (expected name=expression)");
        while (true) {
            out.push_back(assignment());
            skipSpace();
            if (atEnd()) break;
            if (peek() != ',') fail("expected ',' or the end of the map");
            ++pos_;
        }
        return out;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        std::string found = atEnd() ? "the end of the text" : "'" + std::string(1, text_[pos_]) + "'";
        throw ParameterMapError("--map '" + std::string(text_) + "': column " + std::to_string(pos_ + 1) + ": " +
                                what + ", found " + found);
    }
    bool atEnd() const { return pos_ >= text_.size(); }
    char peek() const { return atEnd() ? '\0' : text_[pos_]; }
    void skipSpace() {
        while (!atEnd() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    bool accept(char c) {
        skipSpace();
        if (peek() != c) return false;
        ++pos_;
        return true;
    }
    std::string name() {
        std::size_t start = pos_;
        while (!atEnd() && isNameChar(text_[pos_])) ++pos_;
        return std::string(text_.substr(start, pos_ - start));
    }

    MapAssignment assignment() {
        skipSpace();
        MapAssignment a;
        a.column = pos_ + 1;
        if (!isNameStart(peek())) fail("expected a reference parameter name");
        a.target = name();
        if (!accept('=')) fail("expected '=' after '" + a.target + "'");
        skipSpace();
        std::size_t start = pos_;
        a.expression = expression();
        skipSpace();
        a.text = std::string(text_.substr(start, pos_ - start));
        while (!a.text.empty() && std::isspace(static_cast<unsigned char>(a.text.back()))) a.text.pop_back();
        return a;
    }

    MapExpression binary(MapExpression::Kind kind, MapExpression left, MapExpression right, std::size_t column) {
        MapExpression e;
        e.kind = kind;
        e.column = column;
        e.operands.push_back(std::move(left));
        e.operands.push_back(std::move(right));
        return e;
    }

    MapExpression expression() {
        MapExpression left = term();
        while (true) {
            skipSpace();
            std::size_t column = pos_ + 1;
            if (accept('+')) left = binary(MapExpression::Kind::Add, std::move(left), term(), column);
            else if (accept('-')) left = binary(MapExpression::Kind::Subtract, std::move(left), term(), column);
            else return left;
        }
    }

    MapExpression term() {
        MapExpression left = unary();
        while (true) {
            skipSpace();
            std::size_t column = pos_ + 1;
            if (accept('*')) left = binary(MapExpression::Kind::Multiply, std::move(left), unary(), column);
            else if (accept('/')) left = binary(MapExpression::Kind::Divide, std::move(left), unary(), column);
            else return left;
        }
    }

    // Every recursion (parentheses, sqrt(, unary signs, powers) passes through here.
    MapExpression unary() {
        skipSpace();
        if (++depth_ > kMaxNesting) fail("nested deeper than " + std::to_string(kMaxNesting) + " levels");
        struct Leave {
            int& depth;
            ~Leave() { --depth; }
        } leave{depth_};
        std::size_t column = pos_ + 1;
        if (accept('-')) {
            MapExpression e;
            e.kind = MapExpression::Kind::Negate;
            e.column = column;
            e.operands.push_back(unary());
            return e;
        }
        if (accept('+')) return unary();
        return power();
    }

    MapExpression power() {
        MapExpression base = primary();
        skipSpace();
        std::size_t column = pos_ + 1;
        if (accept('^')) return binary(MapExpression::Kind::Power, std::move(base), unary(), column);
        return base;
    }

    MapExpression primary() {
        skipSpace();
        MapExpression e;
        e.column = pos_ + 1;
        char c = peek();
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            const char* first = text_.data() + pos_;
            auto [end, ec] = std::from_chars(first, text_.data() + text_.size(), e.number);
            if (ec != std::errc()) fail("malformed number");
            pos_ += static_cast<std::size_t>(end - first);
            e.kind = MapExpression::Kind::Number;
            return e;
        }
        if (isNameStart(c)) {
            e.name = name();
            skipSpace();
            if (e.name == "sqrt" && peek() == '(') {
                ++pos_;
                e.kind = MapExpression::Kind::Sqrt;
                e.operands.push_back(expression());
                if (!accept(')')) fail("expected ')' closing sqrt(");
                return e;
            }
            e.kind = MapExpression::Kind::Name;
            return e;
        }
        if (accept('(')) {
            MapExpression inner = expression();
            if (!accept(')')) fail("expected ')'");
            return inner;
        }
        fail("expected a number, a candidate parameter name, 'sqrt(' or '('");
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    int depth_ = 0;
};

void checkNames(const MapExpression& e, const std::string& mapText, const std::vector<ParameterSpec>& candidate) {
    if (e.kind == MapExpression::Kind::Name) {
        bool known = false;
        std::string names;
        for (const auto& spec : candidate) {
            known = known || spec.name == e.name;
            names += (names.empty() ? "" : ", ") + spec.name;
        }
        if (!known)
            throw ParameterMapError("--map '" + mapText + "': column " + std::to_string(e.column) + ": '" + e.name +
                                    "' is not a parameter of the candidate model (it has: " +
                                    (names.empty() ? "none" : names) + ")");
    }
    for (const auto& operand : e.operands) checkNames(operand, mapText, candidate);
}

Rgb<double> evaluate(const MapExpression& e, const ParameterSet& values) {
    auto perChannel = [](Rgb<double> a, Rgb<double> b, auto op) {
        return Rgb<double>(op(a.r, b.r), op(a.g, b.g), op(a.b, b.b));
    };
    switch (e.kind) {
        case MapExpression::Kind::Number: return Rgb<double>(e.number);
        case MapExpression::Kind::Name: return values.color(e.name);
        case MapExpression::Kind::Negate: return evaluate(e.operands[0], values) * -1.0;
        case MapExpression::Kind::Sqrt: {
            Rgb<double> v = evaluate(e.operands[0], values);
            return Rgb<double>(std::sqrt(v.r), std::sqrt(v.g), std::sqrt(v.b));
        }
        default: break;
    }
    Rgb<double> a = evaluate(e.operands[0], values), b = evaluate(e.operands[1], values);
    switch (e.kind) {
        case MapExpression::Kind::Add: return perChannel(a, b, [](double x, double y) { return x + y; });
        case MapExpression::Kind::Subtract: return perChannel(a, b, [](double x, double y) { return x - y; });
        case MapExpression::Kind::Multiply: return perChannel(a, b, [](double x, double y) { return x * y; });
        case MapExpression::Kind::Divide: return perChannel(a, b, [](double x, double y) { return x / y; });
        case MapExpression::Kind::Power: return perChannel(a, b, [](double x, double y) { return std::pow(x, y); });
        default: return Rgb<double>(std::nan(""));
    }
}

const ParameterSpec* findSpec(const std::vector<ParameterSpec>& schema, std::string_view name) {
    for (const auto& spec : schema)
        if (spec.name == name) return &spec;
    return nullptr;
}

}  // namespace

ParameterMap ParameterMap::parse(std::string_view text) {
    if (text.size() > kMaxMapText)
        throw ParameterMapError("--map: " + std::to_string(text.size()) + " characters, more than the limit of " +
                                std::to_string(kMaxMapText) + " (it begins '" + std::string(text.substr(0, 40)) + "...')");
    ParameterMap map;
    map.text_ = std::string(text);
    map.assignments_ = Parser(text).assignments();
    return map;
}

std::vector<MappedParameter> ParameterMap::resolve(const std::vector<ParameterSpec>& reference,
                                                   const std::vector<ParameterSpec>& candidate) const {
    for (std::size_t i = 0; i < assignments_.size(); ++i) {
        const MapAssignment& a = assignments_[i];
        if (!findSpec(reference, a.target)) {
            std::string names;
            for (const auto& spec : reference) names += (names.empty() ? "" : ", ") + spec.name;
            throw ParameterMapError("--map '" + text_ + "': column " + std::to_string(a.column) + ": '" + a.target +
                                    "' is not a parameter of the reference model (it has: " +
                                    (names.empty() ? "none" : names) + ")");
        }
        for (std::size_t j = 0; j < i; ++j)
            if (assignments_[j].target == a.target)
                throw ParameterMapError("--map '" + text_ + "': column " + std::to_string(a.column) + ": '" +
                                        a.target + "' is assigned twice");
        checkNames(a.expression, text_, candidate);
    }
    std::vector<MappedParameter> out;
    for (const auto& spec : reference) {
        MappedParameter m{spec.name, MappedParameter::Source::Default, ""};
        for (const auto& a : assignments_)
            if (a.target == spec.name) m = {spec.name, MappedParameter::Source::Mapped, a.text};
        if (m.source == MappedParameter::Source::Default && findSpec(candidate, spec.name))
            m.source = MappedParameter::Source::SameName;
        out.push_back(m);
    }
    return out;
}

ParameterSet ParameterMap::apply(const std::vector<ParameterSpec>& reference,
                                 const std::vector<ParameterSpec>& candidate,
                                 const ParameterSet& candidateValues) const {
    const std::vector<MappedParameter> sources = resolve(reference, candidate);
    ParameterSet out = ParameterSet::defaults(reference);
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const ParameterSpec& spec = reference[i];
        const MappedParameter& source = sources[i];
        Rgb<double> value = spec.defaultValue;
        std::string origin = "default";
        if (source.source == MappedParameter::Source::Mapped) {
            for (const auto& a : assignments_)
                if (a.target == spec.name) value = evaluate(a.expression, candidateValues);
            origin = "'" + source.expression + "'";
        } else if (source.source == MappedParameter::Source::SameName) {
            value = candidateValues.color(spec.name);
            origin = "the candidate's parameter of the same name";
        }
        auto where = [&] {
            return " (from " + origin + " at candidate parameters " + candidateValues.toString() + ")";
        };
        const bool scalar = spec.kind == ParameterKind::Scalar;
        if (scalar && std::isfinite(value.r) && !(value.r == value.g && value.r == value.b))
            throw ParameterMapError("--map: reference parameter '" + spec.name + "' is a scalar but gets the colour " +
                                    shortestNumber(value.r) + "," + shortestNumber(value.g) + "," +
                                    shortestNumber(value.b) + where());
        for (int c = 0; c < (scalar ? 1 : 3); ++c) {
            if (!std::isfinite(value[c]) || value[c] < spec.min || value[c] > spec.max) {
                std::string channel = scalar ? "" : std::string(" channel ") + "rgb"[c];
                throw ParameterMapError("--map: reference parameter '" + spec.name + "'" + channel + " = " +
                                        shortestNumber(value[c]) + " is outside its range [" + shortestNumber(spec.min) +
                                        ", " + shortestNumber(spec.max) + "]" + where());
            }
        }
        if (scalar) out.set(spec.name, value.r);
        else out.set(spec.name, value);
    }
    return out;
}

std::string ParameterMap::describe(const std::vector<ParameterSpec>& reference,
                                   const std::vector<ParameterSpec>& candidate) const {
    std::ostringstream s;
    const std::vector<MappedParameter> sources = resolve(reference, candidate);
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const MappedParameter& m = sources[i];
        if (i) s << "; ";
        s << m.name << " = ";
        if (m.source == MappedParameter::Source::Mapped) {
            s << m.expression;
        } else if (m.source == MappedParameter::Source::SameName) {
            s << m.name << " (same name)";
        } else {
            const ParameterSpec& spec = reference[i];
            s << "default ";
            if (spec.kind == ParameterKind::Scalar) s << shortestNumber(spec.defaultValue.r);
            else
                s << shortestNumber(spec.defaultValue.r) << "," << shortestNumber(spec.defaultValue.g) << ","
                  << shortestNumber(spec.defaultValue.b);
            s << " (not mapped)";
        }
    }
    return s.str();
}

}  // namespace shadecheck
