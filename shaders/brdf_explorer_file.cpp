#include "shaders/brdf_explorer_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "io/line_words.h"
#include "io/read_file.h"

namespace shadecheck::shaders {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& problem) {
    throw ShaderFileError(file.string() + ":" + std::to_string(line) + ": " + problem);
}

std::string_view trimmed(std::string_view line) {
    while (!line.empty() && isLineSpace(line.front())) line.remove_prefix(1);
    while (!line.empty() && isLineSpace(line.back())) line.remove_suffix(1);
    return line;
}

bool isBlankOrComment(std::string_view line) {
    const std::string_view t = trimmed(line);
    return t.empty() || t.front() == '#';
}

std::optional<double> number(std::string_view token) {
    double value = 0.0;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

enum class Block { None, Parameters, Shader, Sampler };

const char* blockName(Block b) {
    switch (b) {
        case Block::Parameters: return "parameters";
        case Block::Shader: return "shader";
        case Block::Sampler: return "isFunc";
        case Block::None: break;
    }
    return "";
}

std::optional<Block> blockNamed(std::string_view name) {
    for (Block b : {Block::Parameters, Block::Shader, Block::Sampler})
        if (name == blockName(b)) return b;
    return std::nullopt;
}

ShaderParameter parameterLine(std::string_view line, const std::filesystem::path& file, int lineNumber) {
    const std::vector<std::string_view> w = lineWords(line);
    ShaderParameter p;
    p.line = lineNumber;
    const std::string_view type = w[0];
    if (type != "float" && type != "color" && type != "bool")
        fail(file, lineNumber, "unknown parameter type " + quotedToken(type) + " (float, color or bool)");
    if (w.size() < 2) fail(file, lineNumber, "a parameter line names its parameter after the type");
    if (!isShaderIdentifier(w[1]))
        fail(file, lineNumber, "parameter name " + quotedToken(w[1]) +
                                   " is not a GLSL identifier the shader may use (letters, digits, '_'; no 'gl_', '__' "
                                   "or 'shadecheck' prefix)");
    p.name = std::string(w[1]);
    const std::size_t expected = type == "float" ? 5 : type == "color" ? 5 : 3;
    const char* form = type == "float"   ? "float NAME MIN MAX DEFAULT"
                       : type == "color" ? "color NAME R G B"
                                         : "bool NAME DEFAULT";
    if (w.size() != expected)
        fail(file, lineNumber, "expected '" + std::string(form) + "', got " + std::to_string(w.size()) + " words");
    auto numberAt = [&](std::size_t k, const char* what) {
        const auto v = number(w[k]);
        if (!v) fail(file, lineNumber, std::string(what) + " of '" + p.name + "' is " + quotedToken(w[k]) + ", not a finite number");
        return *v;
    };
    if (type == "float") {
        p.kind = ShaderParameterKind::Float;
        p.min = numberAt(2, "the minimum");
        p.max = numberAt(3, "the maximum");
        const double value = numberAt(4, "the default");
        if (!(p.min < p.max))
            fail(file, lineNumber, "the range of '" + p.name + "' is [" + std::string(w[2]) + ", " + std::string(w[3]) +
                                       "]; the minimum must be below the maximum");
        if (value < p.min || value > p.max)
            fail(file, lineNumber, "the default of '" + p.name + "', " + std::string(w[4]) + ", is outside its range [" +
                                       std::string(w[2]) + ", " + std::string(w[3]) + "]");
        p.defaultValue = Rgb<double>(value);
    } else if (type == "color") {
        p.kind = ShaderParameterKind::Color;
        for (int c = 0; c < 3; ++c) {
            const double value = numberAt(2 + static_cast<std::size_t>(c), "a channel");
            if (value < 0.0 || value > 1.0)
                fail(file, lineNumber, "channel " + std::string(1, "RGB"[c]) + " of '" + p.name + "' is " +
                                           std::string(w[2 + static_cast<std::size_t>(c)]) + ", outside [0, 1]");
            p.defaultValue[c] = value;
        }
    } else {
        p.kind = ShaderParameterKind::Bool;
        const std::string_view v = w[2];
        if (v != "0" && v != "1" && v != "true" && v != "false")
            fail(file, lineNumber, "the default of bool '" + p.name + "' is " + quotedToken(v) + " (0, 1, true or false)");
        p.defaultValue = Rgb<double>(v == "1" || v == "true" ? 1.0 : 0.0);
    }
    return p;
}

}  // namespace

BrdfExplorerFile parseBrdfExplorer(std::string_view text, const std::filesystem::path& file) {
    BrdfExplorerFile out;
    out.file = file;
    Block block = Block::None;
    int blockLine = 0, lineNumber = 0;
    bool sawAnalytic = false, sawShader = false, sawParameters = false;
    std::set<std::string> names;
    GlslSource* glsl = nullptr;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        const std::string_view line = text.substr(at, end - at);
        at = end + 1;
        ++lineNumber;
        const std::string_view t = trimmed(line);
        if (t.starts_with("::")) {
            const std::vector<std::string_view> w = lineWords(t);
            const bool begin = w[0] == "::begin", finish = w[0] == "::end";
            if ((!begin && !finish) || w.size() != 2)
                fail(file, lineNumber, "expected '::begin NAME' or '::end NAME', got " + quotedToken(t));
            const std::optional<Block> named = blockNamed(w[1]);
            if (!named) fail(file, lineNumber, "unknown block " + quotedToken(w[1]) + " (parameters, shader or isFunc)");
            if (!sawAnalytic) fail(file, lineNumber, "expected 'analytic' before the first block");
            if (begin) {
                if (block != Block::None)
                    fail(file, lineNumber, std::string("'::begin ") + blockName(*named) + "' inside the " +
                                               blockName(block) + " block opened at line " + std::to_string(blockLine));
                const bool again = (*named == Block::Parameters && sawParameters) || (*named == Block::Shader && sawShader) ||
                                   (*named == Block::Sampler && out.sampler);
                if (again) fail(file, lineNumber, std::string("a second ") + blockName(*named) + " block");
                block = *named;
                blockLine = lineNumber;
                if (block == Block::Parameters) sawParameters = true;
                if (block == Block::Shader) {
                    sawShader = true;
                    glsl = &out.shader;
                }
                if (block == Block::Sampler) glsl = &out.sampler.emplace();
                if (glsl) glsl->firstLine = lineNumber + 1;
            } else {
                if (*named != block)
                    fail(file, lineNumber, std::string("'::end ") + blockName(*named) + "' " +
                                               (block == Block::None ? std::string("outside any block")
                                                                     : std::string("closes the ") + blockName(block) +
                                                                           " block opened at line " + std::to_string(blockLine)));
                block = Block::None;
                glsl = nullptr;
            }
            continue;
        }
        switch (block) {
            case Block::Shader:
            case Block::Sampler:
                glsl->text.append(line).push_back('\n');
                break;
            case Block::Parameters: {
                if (isBlankOrComment(line)) break;
                ShaderParameter p = parameterLine(t, file, lineNumber);
                if (!names.insert(p.name).second) {
                    const auto first = std::find_if(out.parameters.begin(), out.parameters.end(),
                                                    [&](const ShaderParameter& q) { return q.name == p.name; });
                    fail(file, lineNumber, "parameter '" + p.name + "' is declared twice (first at line " +
                                               std::to_string(first->line) + ")");
                }
                out.parameters.push_back(std::move(p));
                break;
            }
            case Block::None:
                if (isBlankOrComment(line)) break;
                if (!sawAnalytic && t == "analytic") {
                    sawAnalytic = true;
                    break;
                }
                if (!sawAnalytic)
                    fail(file, lineNumber, "expected 'analytic' (a BRDF Explorer analytic BRDF), got " + quotedToken(t) +
                                               "; measured BRDF Explorer files are not read here");
                fail(file, lineNumber, "unexpected text outside a ::begin ... ::end block: " + quotedToken(t));
        }
    }
    if (block != Block::None)
        fail(file, lineNumber, std::string("the file ends inside the ") + blockName(block) + " block opened at line " +
                                   std::to_string(blockLine) + " (no '::end " + blockName(block) + "')");
    if (!sawAnalytic) fail(file, lineNumber, "expected 'analytic' (a BRDF Explorer analytic BRDF): the file has none");
    if (!sawShader) fail(file, lineNumber, "no '::begin shader' block (it defines vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y))");
    // Named here rather than by the compiler, whose message would point into the generated main.
    if (!definesFunction(out.shader.text, "BRDF"))
        fail(file, out.shader.firstLine - 1,
             "the shader block defines no BRDF function (vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y))");
    if (out.sampler && !definesFunction(out.sampler->text, "sampleBRDF"))
        fail(file, out.sampler->firstLine - 1,
             "the isFunc block defines no sampleBRDF function (vec3 sampleBRDF(float u, float v, vec3 normal, vec3 "
             "tangent, vec3 bitangent, out vec3 wi, out float pdf))");
    return out;
}

BrdfExplorerFile readBrdfExplorerFile(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readFileWhole(file, kMaxShaderFileBytes);
    } catch (const InputFileError& e) {
        throw ShaderFileError(e.what());
    }
    return parseBrdfExplorer(text, file);
}

ShaderProgram programOf(const BrdfExplorerFile& file) {
    return {file.file,
            file.parameters,
            file.shader,
            ShaderConvention::BrdfExplorer,
            ShaderLanguage::Glsl,
            file.sampler ? ShaderSampler::SamplesOnly : ShaderSampler::None,
            file.sampler.value_or(GlslSource{})};
}

}  // namespace shadecheck::shaders
