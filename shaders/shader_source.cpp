#include "shaders/shader_source.h"

#include <cctype>

#include "io/line_words.h"

namespace shadecheck::shaders {

bool isShaderIdentifier(std::string_view name) {
    if (name.empty() || name.size() > 64) return false;
    if (std::isdigit(static_cast<unsigned char>(name.front()))) return false;
    for (char c : name)
        if (!isIdentifierChar(c)) return false;
    return !name.starts_with("gl_") && name.find("__") == std::string_view::npos && !name.starts_with("shadecheck");
}

bool definesFunction(std::string_view glsl, std::string_view name) {
    for (std::size_t at = glsl.find(name); at != std::string_view::npos; at = glsl.find(name, at + 1)) {
        if (at > 0 && isIdentifierChar(glsl[at - 1])) continue;
        std::size_t next = at + name.size();
        while (next < glsl.size() && isLineSpace(glsl[next])) ++next;
        if (next < glsl.size() && glsl[next] == '(') return true;
    }
    return false;
}

std::vector<ParameterSpec> schemaOf(const std::vector<ShaderParameter>& parameters) {
    std::vector<ParameterSpec> schema;
    for (const auto& p : parameters) {
        ParameterSpec spec;
        spec.name = p.name;
        spec.kind = p.kind == ShaderParameterKind::Color ? ParameterKind::Color : ParameterKind::Scalar;
        spec.min = p.kind == ShaderParameterKind::Float ? p.min : 0.0;
        spec.max = p.kind == ShaderParameterKind::Float ? p.max : 1.0;
        spec.defaultValue = p.defaultValue;
        spec.description = p.kind == ShaderParameterKind::Bool ? "bool (0 or 1)" : p.description;
        schema.push_back(spec);
    }
    return schema;
}

}  // namespace shadecheck::shaders
