#include "shaders/shader_file.h"

#include <algorithm>
#include <set>

#include "io/json_reader.h"
#include "io/printable_text.h"
#include "io/read_file.h"

namespace shadecheck::shaders {
namespace {

// A problem of the whole file: no line of it is to blame.
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem) {
    throw ShaderFileError(file.string() + ": " + problem);
}

// The GLSL with its "#version" line blanked (the generated shader states its own version first;
// the line count is kept, so that messages still name the user's lines).
std::string withoutVersionLine(std::string_view glsl) {
    std::string text(glsl);
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        const std::size_t first = text.find_first_not_of(" \t", at);
        if (first < end && text.compare(first, 8, "#version") == 0) {
            text.erase(at, end - at);
            break;
        }
        at = end + 1;
    }
    return text;
}

// Printable text of at most 200 characters (a name or a one-line summary).
std::string lineOfText(const JsonNode& node) {
    const std::string text = node.string();
    if (text.size() > 200) node.fail("longer than 200 characters");
    if (const auto at = firstControlCharacter(text))
        node.fail("holds the control character " + at->describe() + " at byte " + std::to_string(at->offset));
    return text;
}

// A model or preset name: lower-case letters, digits and dashes ("my-ggx"), at most 64, not
// starting with a dash (it goes into reproduce lines and file names).
bool isModelName(std::string_view name) {
    return !name.empty() && name.size() <= 64 && name.front() != '-' &&
           std::all_of(name.begin(), name.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

std::string modelName(const JsonNode& node) {
    const std::string name = lineOfText(node);
    if (!isModelName(name)) node.fail("\"" + name + "\" is not a model name (lower-case letters, digits and '-', at most 64)");
    return name;
}

Rgb<double> colorIn01(const JsonNode& node) {
    if (node.arraySize() != 3) node.fail("expected [r, g, b]");
    return {node.at(std::size_t(0)).numberIn(0.0, 1.0), node.at(std::size_t(1)).numberIn(0.0, 1.0),
            node.at(std::size_t(2)).numberIn(0.0, 1.0)};
}

ShaderParameter parameter(const JsonNode& node) {
    node.requireObject({"name", "type", "min", "max", "default", "description"});
    ShaderParameter p;
    const JsonNode name = node.at("name");
    p.name = name.string();
    if (!isShaderIdentifier(p.name))
        name.fail("\"" + p.name + "\" is not a GLSL identifier the shader may use (letters, digits, '_'; no 'gl_', "
                  "'__' or 'shadecheck' prefix; at most 64)");
    if (node.has("description")) p.description = lineOfText(node.at("description"));
    const JsonNode type = node.at("type");
    const std::string kind = type.string();
    if (kind == "float") {
        p.kind = ShaderParameterKind::Float;
        p.min = node.at("min").number();
        p.max = node.at("max").number();
        if (!(p.min < p.max)) node.at("max").fail("the maximum must be above the minimum");
        p.defaultValue = Rgb<double>(node.at("default").numberIn(p.min, p.max));
        return p;
    }
    for (const char* key : {"min", "max"})
        if (node.has(key)) node.at(key).fail("only a float parameter has a range (a color's is [0, 1], a bool's 0 or 1)");
    if (kind == "color") {
        p.kind = ShaderParameterKind::Color;
        p.defaultValue = colorIn01(node.at("default"));
    } else if (kind == "bool") {
        p.kind = ShaderParameterKind::Bool;
        p.defaultValue = Rgb<double>(node.at("default").boolean() ? 1.0 : 0.0);
    } else {
        type.fail("unknown parameter type \"" + kind + "\" (float, color or bool)");
    }
    return p;
}

Preset preset(const JsonNode& node, const std::vector<ShaderParameter>& parameters,
              const std::vector<ParameterSpec>& schema) {
    node.requireObject({"name", "values", "lossless", "note"});
    Preset p;
    p.name = modelName(node.at("name"));
    p.values = ParameterSet::defaults(schema);
    if (node.has("lossless")) p.lossless = node.at("lossless").boolean();
    if (node.has("note")) p.note = lineOfText(node.at("note"));
    if (!node.has("values")) return p;
    const JsonNode values = node.at("values");
    values.requireObject();
    for (const auto& [key, unused] : values.value().items()) {
        const JsonNode value = values.at(key);
        const auto declared = std::find_if(parameters.begin(), parameters.end(),
                                           [&](const ShaderParameter& q) { return q.name == key; });
        if (declared == parameters.end()) value.fail("no parameter is named \"" + key + "\"");
        switch (declared->kind) {
            case ShaderParameterKind::Float:
                p.values.set(key, value.numberIn(declared->min, declared->max));
                break;
            case ShaderParameterKind::Color: p.values.set(key, colorIn01(value)); break;
            case ShaderParameterKind::Bool: p.values.set(key, value.boolean() ? 1.0 : 0.0); break;
        }
    }
    return p;
}

Claims claims(const JsonNode& node) {
    Claims out{.reciprocal = false, .energyConserving = false, .isotropic = false, .hasDeltaLobe = false};
    for (std::size_t k = 0, n = node.arraySize(); k < n; ++k) {
        const JsonNode claim = node.at(k);
        const std::string name = claim.string();
        const auto field = claimNamed(name);
        if (!field || name == "delta")
            claim.fail("unknown claim \"" + name + "\" (reciprocal, energy-conserving or isotropic; a GLSL sampler " +
                       "draws no delta lobe)");
        out.*(*field) = true;
    }
    return out;
}

void describe(ShaderFile& out, std::string_view text, const std::filesystem::path& file) {
    nlohmann::json document;
    try {
        document = parseJsonDocument(text, file.string());
    } catch (const JsonInputError& e) {
        throw ShaderFileError(e.what());
    }
    try {
        const JsonNode root(document, file.string());
        root.requireObject({"name", "summary", "citation", "claims", "parameters", "presets"});
        if (root.has("name")) out.name = modelName(root.at("name"));
        if (root.has("summary")) out.summary = lineOfText(root.at("summary"));
        if (root.has("citation")) out.citation = lineOfText(root.at("citation"));
        if (root.has("claims")) out.claims = claims(root.at("claims"));
        std::set<std::string> names;
        if (root.has("parameters")) {
            const JsonNode list = root.at("parameters");
            for (std::size_t k = 0, n = list.arraySize(); k < n; ++k) {
                ShaderParameter p = parameter(list.at(k));
                if (!names.insert(p.name).second) list.at(k).at("name").fail("a second parameter named \"" + p.name + "\"");
                out.program.parameters.push_back(std::move(p));
            }
        }
        const std::vector<ParameterSpec> schema = schemaOf(out.program.parameters);
        names.clear();
        if (root.has("presets")) {
            const JsonNode list = root.at("presets");
            for (std::size_t k = 0, n = list.arraySize(); k < n; ++k) {
                Preset p = preset(list.at(k), out.program.parameters, schema);
                if (!names.insert(p.name).second) list.at(k).at("name").fail("a second preset named \"" + p.name + "\"");
                out.presets.push_back(std::move(p));
            }
        }
    } catch (const JsonInputError& e) {
        throw ShaderFileError(e.what());
    }
}

std::string readText(const std::filesystem::path& file) {
    try {
        return readFileWhole(file, kMaxShaderFileBytes);
    } catch (const InputFileError& e) {
        throw ShaderFileError(e.what());
    }
}

}  // namespace

std::optional<bool Claims::*> claimNamed(std::string_view name) {
    if (name == "reciprocal") return &Claims::reciprocal;
    if (name == "energy-conserving") return &Claims::energyConserving;
    if (name == "isotropic") return &Claims::isotropic;
    if (name == "delta") return &Claims::hasDeltaLobe;
    return std::nullopt;
}

std::filesystem::path descriptionPath(const std::filesystem::path& shaderFile) {
    return std::filesystem::path(shaderFile).replace_extension(".json");
}

ShaderFile parseShaderFile(std::string_view code, const std::filesystem::path& file, ShaderLanguage language,
                           std::optional<std::string_view> description, const std::filesystem::path& descriptionFile) {
    ShaderFile out;
    out.name = file.stem().string();
    out.program.file = file;
    out.program.convention = ShaderConvention::Plain;
    out.program.language = language;
    out.program.source = {language == ShaderLanguage::Glsl ? withoutVersionLine(code) : std::string(code), 1};
    if (description) describe(out, *description, descriptionFile);
    // The functions the generated main calls, named here rather than by the compiler, whose
    // message would point into the generated main.
    const std::string& text = out.program.source.text;
    if (!definesFunction(text, "eval")) fail(file, "defines no eval function (vec3 eval(vec3 wi, vec3 wo))");
    const bool pdf = definesFunction(text, "pdf"), sampler = definesFunction(text, "sampleBrdf");
    if (pdf != sampler)
        fail(file, std::string("defines ") + (pdf ? "pdf but no sampleBrdf" : "sampleBrdf but no pdf") +
                 ": a sampler is both (float pdf(vec3 wi, vec3 wo); bool sampleBrdf(vec2 u, vec3 wo, out vec3 wi, out "
                 "float pdf)) or neither");
    out.program.sampler = pdf ? ShaderSampler::PdfAndSample : ShaderSampler::None;
    if (!isModelName(out.name))
        fail(file, "the file's name \"" + out.name + "\" is no model name: give one as \"name\" in " +
                          descriptionFile.filename().string() + " (lower-case letters, digits and '-')");
    return out;
}

ShaderFile readShaderFile(const std::filesystem::path& file) {
    const std::string code = readText(file);
    const ShaderLanguage language = file.extension() == ".hlsl" ? ShaderLanguage::Hlsl : ShaderLanguage::Glsl;
    const std::filesystem::path description = descriptionPath(file);
    std::error_code error;
    if (!std::filesystem::exists(description, error))
        return parseShaderFile(code, file, language, std::nullopt, description);
    const std::string text = readText(description);
    return parseShaderFile(code, file, language, text, description);
}

}  // namespace shadecheck::shaders
