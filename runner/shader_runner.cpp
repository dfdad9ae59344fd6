#include "runner/shader_runner.h"

#include <sstream>
#include <stdexcept>

#include "io/command_line.h"
#include "shaders/shader_model.h"

namespace shadecheck::runner {

Claims parseClaims(const std::string& text) {
    Claims claims{.reciprocal = false, .energyConserving = false, .isotropic = false, .hasDeltaLobe = false};
    std::stringstream list(text);
    for (std::string claim; std::getline(list, claim, ',');) {
        const auto field = shaders::claimNamed(claim);
        if (!field)
            throw std::invalid_argument("--claims: unknown claim '" + claim +
                                        "' (reciprocal, energy-conserving, isotropic, delta; comma-separated)");
        claims.*(*field) = true;
    }
    return claims;
}

ModelEntry loadShaderModel(const ShaderRunOptions& options) {
    if (!options.glsl.empty()) {
        if (!options.brdfExplorer.empty()) throw std::invalid_argument("--brdf-explorer and --glsl: give one shader at a time");
        if (!options.claims.empty())
            throw std::invalid_argument("--claims: only with --brdf-explorer (a GLSL file states its claims in " +
                                        shaders::descriptionPath(options.glsl).filename().string() + ")");
        return shaders::glslModel(shaders::readGlslFile(options.glsl), options.vulkanDevice);
    }
    const Claims claims = parseClaims(options.claims);
    return shaders::brdfExplorerModel(shaders::readBrdfExplorerFile(options.brdfExplorer), claims, options.vulkanDevice);
}

std::string withShaderSource(const std::string& reproduce, const ShaderRunOptions& options) {
    // The suite's lines begin "shadecheck validate"; the shader's options follow that word.
    const std::string prefix = "shadecheck validate";
    if (reproduce.rfind(prefix, 0) != 0) return reproduce;
    const std::string source = CommandLine("shadecheck")
                                   .arg("validate")
                                   .optionIfGiven("--brdf-explorer", options.brdfExplorer.string())
                                   .optionIfGiven("--glsl", options.glsl.string())
                                   .optionIfGiven("--claims", options.claims)
                                   .optionIfGiven("--vulkan-device", options.vulkanDevice)
                                   .text();
    return source + reproduce.substr(prefix.size());
}

}  // namespace shadecheck::runner
