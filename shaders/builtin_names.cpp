#include "shaders/builtin_names.h"

#include <cctype>
#include <vector>

#include "shaders/shader_source.h"

namespace shadecheck::shaders {
namespace {

// The built-in functions of GLSL 4.50 (§8) a compute shader sees, by name.
const std::set<std::string_view>& builtinFunctions() {
    static const std::set<std::string_view> names = {
        "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh",
        "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "abs", "sign", "floor", "trunc", "round",
        "roundEven", "ceil", "fract", "mod", "modf", "min", "max", "clamp", "mix", "step", "smoothstep", "isnan",
        "isinf", "floatBitsToInt", "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat", "fma", "frexp", "ldexp",
        "packUnorm2x16", "packSnorm2x16", "packUnorm4x8", "packSnorm4x8", "unpackUnorm2x16", "unpackSnorm2x16",
        "unpackUnorm4x8", "unpackSnorm4x8", "packHalf2x16", "unpackHalf2x16", "packDouble2x32", "unpackDouble2x32",
        "length", "distance", "dot", "cross", "normalize", "faceforward", "reflect", "refract", "matrixCompMult",
        "outerProduct", "transpose", "determinant", "inverse", "lessThan", "lessThanEqual", "greaterThan",
        "greaterThanEqual", "equal", "notEqual", "any", "all", "not", "uaddCarry", "usubBorrow", "umulExtended",
        "imulExtended", "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "bitCount", "findLSB", "findMSB",
        "atomicAdd", "atomicMin", "atomicMax", "atomicAnd", "atomicOr", "atomicXor", "atomicExchange",
        "atomicCompSwap", "barrier", "memoryBarrier", "memoryBarrierShared", "groupMemoryBarrier", "noise1", "noise2",
        "noise3", "noise4"};
    return names;
}

// The types a function definition or prototype may return.
bool isType(std::string_view word) {
    static const std::set<std::string_view> scalars = {"void", "bool", "int", "uint", "float", "double"};
    if (scalars.count(word)) return true;
    for (std::string_view prefix : {"vec", "dvec", "bvec", "ivec", "uvec", "mat", "dmat"})
        if (word.starts_with(prefix) && word.size() > prefix.size() && std::isdigit(static_cast<unsigned char>(word[prefix.size()])))
            return true;
    return false;
}

bool isWordStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }

// An identifier of the code (not of a comment) and where it is.
struct Word {
    std::size_t at;
    std::string_view text;
    bool call;  // the next character that is not space is '('
};

std::vector<Word> codeWords(std::string_view glsl) {
    std::vector<Word> words;
    for (std::size_t k = 0; k < glsl.size();) {
        if (glsl.compare(k, 2, "//") == 0) {
            k = glsl.find('\n', k);
            if (k == std::string_view::npos) break;
            continue;
        }
        if (glsl.compare(k, 2, "/*") == 0) {
            k = glsl.find("*/", k + 2);
            if (k == std::string_view::npos) break;
            k += 2;
            continue;
        }
        if (std::isdigit(static_cast<unsigned char>(glsl[k]))) {  // a number: 1e5, 0x1F, 2.0f
            while (k < glsl.size() && (isIdentifierChar(glsl[k]) || glsl[k] == '.')) ++k;
            continue;
        }
        if (!isWordStart(glsl[k])) {
            ++k;
            continue;
        }
        const std::size_t begin = k;
        while (k < glsl.size() && isIdentifierChar(glsl[k])) ++k;
        std::size_t next = k;
        while (next < glsl.size() && std::isspace(static_cast<unsigned char>(glsl[next]))) ++next;
        words.push_back({begin, glsl.substr(begin, k - begin), next < glsl.size() && glsl[next] == '('});
    }
    return words;
}

}  // namespace

RenamedGlsl renameUserBuiltins(std::string_view glsl) {
    RenamedGlsl out;
    const std::vector<Word> words = codeWords(glsl);
    for (std::size_t k = 1; k < words.size(); ++k)
        // "vec3 reflect(" defines; "float(max(" converts what max returns.
        if (words[k].call && !words[k - 1].call && isType(words[k - 1].text) && builtinFunctions().count(words[k].text))
            out.names.emplace(words[k].text);
    out.text.reserve(glsl.size());
    std::size_t copied = 0;
    for (const Word& w : words) {
        if (!w.call || !out.names.count(std::string(w.text))) continue;
        out.text.append(glsl.substr(copied, w.at - copied)).append(kRenamedBuiltinPrefix).append(w.text);
        copied = w.at + w.text.size();
    }
    out.text.append(glsl.substr(copied));
    return out;
}

}  // namespace shadecheck::shaders
