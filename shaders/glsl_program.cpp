#include "shaders/glsl_program.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>

#include <sstream>

#include "shaders/builtin_names.h"

namespace shadecheck::shaders {
namespace {

const char* glslType(ShaderParameterKind kind) {
    switch (kind) {
        case ShaderParameterKind::Color: return "vec3";
        case ShaderParameterKind::Bool: return "bool";
        case ShaderParameterKind::Float: break;
    }
    return "float";
}

const char* hlslType(ShaderParameterKind kind) {
    switch (kind) {
        case ShaderParameterKind::Color: return "float3";
        case ShaderParameterKind::Bool: return "bool";
        case ShaderParameterKind::Float: break;
    }
    return "float";
}

// A string for a #line directive: the file name with '"' and '\' dropped (they cannot be escaped).
std::string lineDirectiveName(const std::filesystem::path& file) {
    std::string name;
    for (char c : file.filename().string())
        if (c != '"' && c != '\\' && c != '\n') name.push_back(c);
    return name;
}

std::string glslComputeShader(const ShaderProgram& program) {
    const ParameterLayout layout = parameterLayout(program.parameters);
    std::ostringstream s;
    s << "#version 450\n"
         "#extension GL_GOOGLE_cpp_style_line_directive : require\n"
         "layout(local_size_x = "
      << kWorkGroupSize
      << ") in;\n"
         "layout(std430, set = 0, binding = 0) readonly buffer ShadecheckInputs { vec4 shadecheckInputs[]; };\n"
         "layout(std430, set = 0, binding = 1) writeonly buffer ShadecheckOutputs { vec4 shadecheckOutputs[]; };\n"
         "layout(std140, set = 0, binding = 2) uniform ShadecheckParameters {\n";
    if (program.parameters.empty()) s << "    float shadecheckNoParameters;\n";
    for (std::size_t k = 0; k < program.parameters.size(); ++k)
        s << "    layout(offset = " << layout.offsets[k] << ") " << glslType(program.parameters[k].kind) << " "
          << program.parameters[k].name << ";\n";
    s << "};\n"
         "layout(push_constant) uniform ShadecheckBatch { uint shadecheckCount; uint shadecheckEntry; };\n";
    s << "#line " << program.source.firstLine << " \"" << lineDirectiveName(program.file) << "\"\n"
      << renameUserBuiltins(program.source.text).text;
    if (program.sampler == ShaderSampler::SamplesOnly)
        s << "\n#line " << program.samplerSource.firstLine << " \"" << lineDirectiveName(program.file) << "\"\n"
          << renameUserBuiltins(program.samplerSource.text).text;
    const bool brdfExplorer = program.convention == ShaderConvention::BrdfExplorer;
    const char* evalCall = brdfExplorer ? "BRDF(wi, wo, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0))"
                                        : "eval(wi, wo)";
    s << "\n#line 1 \"" << kGeneratedMainName << "\"\n"
         "vec3 shadecheckEval(vec3 wi, vec3 wo) { return "
      << evalCall
      << "; }\n"
         "void main() {\n"
         "    uint i = gl_GlobalInvocationID.x;\n"
         "    if (i >= shadecheckCount) return;\n"
         "    vec4 a = shadecheckInputs[2u * i];\n"
         "    vec4 b = shadecheckInputs[2u * i + 1u];\n"
         "    vec4 first = vec4(0.0);\n"
         "    vec4 second = vec4(0.0);\n"
         "    if (shadecheckEntry == 0u) {\n"
         "        first = vec4(shadecheckEval(a.xyz, b.xyz), 0.0);\n";
    if (program.sampler == ShaderSampler::PdfAndSample)
        s << "    } else if (shadecheckEntry == 1u) {\n"
             "        first.x = pdf(a.xyz, b.xyz);\n";
    // sampleBRDF's return value has no meaning in the format (BRDF Explorer itself never calls
    // it); a direction is drawn where its density is positive.
    const char* draw = program.sampler == ShaderSampler::SamplesOnly
                           ? "        sampleBRDF(a.x, a.y, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), "
                             "wi, density);\n"
                             "        bool drawn = density > 0.0;\n"
                           : "        bool drawn = sampleBrdf(a.xy, b.xyz, wi, density);\n";
    if (program.sampler != ShaderSampler::None)
        s << "    } else {\n"
             "        vec3 wi = vec3(0.0);\n"
             "        float density = 0.0;\n"
          << draw
          << "        first = vec4(wi, drawn ? 1.0 : 0.0);\n"
             "        second = vec4(drawn ? shadecheckEval(wi, b.xyz) : vec3(0.0), density);\n";
    s << "    }\n"
         "    shadecheckOutputs[2u * i] = first;\n"
         "    shadecheckOutputs[2u * i + 1u] = second;\n"
         "}\n";
    return s.str();
}

// The same in HLSL: the parameters in a constant buffer at the same std140 offsets (packoffset
// names each by register and component), the bindings given as Vulkan's.
std::string hlslComputeShader(const ShaderProgram& program) {
    const ParameterLayout layout = parameterLayout(program.parameters);
    std::ostringstream s;
    s << "[[vk::binding(0, 0)]] StructuredBuffer<float4> shadecheckInputs;\n"
         "[[vk::binding(1, 0)]] RWStructuredBuffer<float4> shadecheckOutputs;\n"
         "[[vk::binding(2, 0)]] cbuffer ShadecheckParameters {\n";
    if (program.parameters.empty()) s << "    float shadecheckNoParameters : packoffset(c0.x);\n";
    for (std::size_t k = 0; k < program.parameters.size(); ++k) {
        const std::uint32_t offset = layout.offsets[k];
        s << "    " << hlslType(program.parameters[k].kind) << " " << program.parameters[k].name << " : packoffset(c"
          << offset / 16 << "." << "xyzw"[(offset % 16) / 4] << ");\n";
    }
    s << "};\n"
         "[[vk::push_constant]] cbuffer ShadecheckBatch { uint shadecheckCount; uint shadecheckEntry; };\n";
    s << "#line " << program.source.firstLine << " \"" << lineDirectiveName(program.file) << "\"\n" << program.source.text;
    s << "\n#line 1 \"" << kGeneratedMainName << "\"\n"
         "[numthreads("
      << kWorkGroupSize
      << ", 1, 1)]\n"
         "void main(uint3 shadecheckId : SV_DispatchThreadID) {\n"
         "    uint i = shadecheckId.x;\n"
         "    if (i >= shadecheckCount) return;\n"
         "    float4 a = shadecheckInputs[2 * i];\n"
         "    float4 b = shadecheckInputs[2 * i + 1];\n"
         "    float4 first = float4(0.0, 0.0, 0.0, 0.0);\n"
         "    float4 second = float4(0.0, 0.0, 0.0, 0.0);\n"
         "    if (shadecheckEntry == 0) {\n"
         "        first = float4(eval(a.xyz, b.xyz), 0.0);\n";
    if (program.sampler == ShaderSampler::PdfAndSample)
        s << "    } else if (shadecheckEntry == 1) {\n"
             "        first.x = pdf(a.xyz, b.xyz);\n"
             "    } else {\n"
             "        float3 wi = float3(0.0, 0.0, 0.0);\n"
             "        float density = 0.0;\n"
             "        bool drawn = sampleBrdf(a.xy, b.xyz, wi, density);\n"
             "        first = float4(wi, drawn ? 1.0 : 0.0);\n"
             "        second = float4(drawn ? eval(wi, b.xyz) : float3(0.0, 0.0, 0.0), density);\n";
    s << "    }\n"
         "    shadecheckOutputs[2 * i] = first;\n"
         "    shadecheckOutputs[2 * i + 1] = second;\n"
         "}\n";
    return s.str();
}

// The functions the generated main calls, as the file's convention declares them.
std::string expectedSignatures(const ShaderProgram& program) {
    const bool hlsl = program.language == ShaderLanguage::Hlsl;
    if (program.convention == ShaderConvention::BrdfExplorer) {
        std::string s = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";
        if (program.sampler == ShaderSampler::SamplesOnly)
            s += " and, in the isFunc block, vec3 sampleBRDF(float u, float v, vec3 normal, vec3 tangent, vec3 bitangent, "
                 "out vec3 wi, out float pdf)";
        return s;
    }
    std::string s = hlsl ? "float3 eval(float3 wi, float3 wo)" : "vec3 eval(vec3 wi, vec3 wo)";
    if (program.sampler == ShaderSampler::PdfAndSample)
        s += hlsl ? ", float pdf(float3 wi, float3 wo) and bool sampleBrdf(float2 u, float3 wo, out float3 wi, out float pdf)"
                  : ", float pdf(vec3 wi, vec3 wo) and bool sampleBrdf(vec2 u, vec3 wo, out vec3 wi, out float pdf)";
    return s;
}

}  // namespace

std::vector<std::uint32_t> compileProgram(const ShaderProgram& program) {
    try {
        return compileComputeShader(computeShader(program), program.file.string(), program.language);
    } catch (const ShaderCompileError& e) {
        // An error in the generated main is a call it makes that the file's functions do not
        // match: say which functions it calls, since its lines are not the user's.
        const std::string message = e.what();
        if (message.find(kGeneratedMainName) == std::string::npos) throw;
        throw ShaderCompileError(message + "\n(" + kGeneratedMainName +
                                 " is the code shadecheck adds, which calls the file's functions: it expects " +
                                 expectedSignatures(program) + ")");
    }
}

std::string computeShader(const ShaderProgram& program) {
    return program.language == ShaderLanguage::Hlsl ? hlslComputeShader(program) : glslComputeShader(program);
}


ParameterLayout parameterLayout(const std::vector<ShaderParameter>& parameters) {
    ParameterLayout layout;
    std::uint32_t offset = 0;
    for (const auto& p : parameters) {
        const bool vector = p.kind == ShaderParameterKind::Color;
        const std::uint32_t alignment = vector ? 16 : 4;
        offset = (offset + alignment - 1) / alignment * alignment;
        layout.offsets.push_back(offset);
        offset += vector ? 12 : 4;
    }
    layout.size = std::max<std::uint32_t>(16, (offset + 15) / 16 * 16);
    return layout;
}

std::vector<std::uint32_t> compileComputeShader(const std::string& source, const std::string& name, ShaderLanguage language) {
    // glslang's process-wide tables, made once (FinalizeProcess is left to the process's end).
    static std::once_flag initialised;
    std::call_once(initialised, [] { glslang::InitializeProcess(); });
    glslang::TShader shader(EShLangCompute);
    const char* text = source.c_str();
    const char* names = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, nullptr, &names, 1);
    const bool hlsl = language == ShaderLanguage::Hlsl;
    shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan,
                       100);
    if (hlsl) shader.setEntryPoint("main");
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
    const auto messages =
        static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules | (hlsl ? EShMsgReadHlsl : EShMsgDefault));
    auto failure = [&](const char* log) {
        std::string message = log;
        while (!message.empty() && (message.back() == '\n' || message.back() == '\0')) message.pop_back();
        return ShaderCompileError(name + ": the shader does not compile" + (message.empty() ? "" : ":\n" + message));
    };
    if (!shader.parse(GetDefaultResources(), 450, false, messages)) throw failure(shader.getInfoLog());
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) throw failure(program.getInfoLog());
    std::vector<std::uint32_t> spirv;
    glslang::SpvOptions options;
    options.disableOptimizer = false;
    glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), spirv, &options);
    return spirv;
}

}  // namespace shadecheck::shaders
