#include "runner/shader_runner.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "io/command_line.h"
#include "plugin/isolated_process.h"
#include "runner/crash_result.h"
#include "runner/isolated_validators.h"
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

nlohmann::json shaderRunOptionsJson(const ShaderRunOptions& o) {
    return {{"glsl", o.glsl.string()},
            {"hlsl", o.hlsl.string()},
            {"brdfExplorer", o.brdfExplorer.string()},
            {"claims", o.claims},
            {"vulkanDevice", o.vulkanDevice}};
}

ShaderRunOptions shaderRunOptionsFromJson(const nlohmann::json& j) {
    ShaderRunOptions o;
    o.glsl = j.at("glsl").get<std::string>();
    o.hlsl = j.at("hlsl").get<std::string>();
    o.brdfExplorer = j.at("brdfExplorer").get<std::string>();
    o.claims = j.at("claims").get<std::string>();
    o.vulkanDevice = j.at("vulkanDevice").get<std::string>();
    return o;
}

ModelEntry loadShaderModel(const ShaderRunOptions& options, shaders::ShaderPlacement placement) {
    if (options.filesGiven() > 1)
        throw std::invalid_argument("--brdf-explorer, --glsl and --hlsl: give one shader at a time");
    if (!options.plainFile().empty()) {
        if (!options.claims.empty())
            throw std::invalid_argument("--claims: only with --brdf-explorer (a GLSL or HLSL file states its claims in " +
                                        shaders::descriptionPath(options.plainFile()).filename().string() + ")");
        return shaders::shaderFileModel(shaders::readShaderFile(options.plainFile()), options.vulkanDevice, placement);
    }
    const Claims claims = parseClaims(options.claims);
    return shaders::brdfExplorerModel(shaders::readBrdfExplorerFile(options.brdfExplorer), claims, options.vulkanDevice,
                                      placement);
}

std::string shaderNote(const ModelEntry& shader) { return "shader: " + shader.info.summary; }

std::string withShaderSource(const std::string& reproduce, const ShaderRunOptions& options) {
    // The suite's lines begin "shadecheck validate"; the shader's options follow that word.
    const std::string prefix = "shadecheck validate";
    if (reproduce.rfind(prefix, 0) != 0) return reproduce;
    const std::string source = CommandLine("shadecheck")
                                   .arg("validate")
                                   .optionIfGiven("--brdf-explorer", options.brdfExplorer.string())
                                   .optionIfGiven("--glsl", options.glsl.string())
                                   .optionIfGiven("--hlsl", options.hlsl.string())
                                   .optionIfGiven("--claims", options.claims)
                                   .optionIfGiven("--vulkan-device", options.vulkanDevice)
                                   .text();
    return source + reproduce.substr(prefix.size());
}

namespace {

// argv: __shader-worker SHADER-JSON PRESET VALIDATOR[,VALIDATOR...] TIER SEED|derived PRECISION|declared
constexpr int kWorkerArguments = 8;

std::vector<std::string> workerArguments(const ShaderRunOptions& o, const std::filesystem::path& self,
                                         const std::string& preset, const std::string& validators, Tier tier,
                                         std::optional<std::uint64_t> seed, std::optional<DeclaredPrecision> precision) {
    return {self.string(),
            "__shader-worker",
            shaderRunOptionsJson(o).dump(),  // the files as given: the child runs in this folder, and reproduce lines name them so
            preset,
            validators,
            toString(tier),
            seed ? std::to_string(*seed) : "derived",
            precision ? toString(*precision) : "declared"};
}

}  // namespace

std::vector<ValidationResult> runShaderCases(const ShaderRunOptions& options, const std::vector<SuiteCase>& cases,
                                             Tier tier, std::optional<std::uint64_t> seed,
                                             std::optional<DeclaredPrecision> precision,
                                             std::chrono::milliseconds timeout, const std::filesystem::path& self) {
    const std::string judgedAt = toString(precision.value_or(DeclaredPrecision::Float32));
    std::vector<ValidationResult> results;
    for (std::size_t first = 0; first < cases.size();) {
        std::size_t last = first;
        while (last < cases.size() && cases[last].preset == cases[first].preset) ++last;
        const std::string& model = cases[first].model->info.name;
        const std::string& preset = cases[first].preset->name;
        std::vector<std::string> validators;
        for (std::size_t k = first; k < last; ++k) validators.push_back(cases[k].validator->name);
        auto argv = [&](const std::string& list) {
            return workerArguments(options, self, preset, list, tier, seed, precision);
        };
        auto crashed = [&](const std::string& validator, const ChildOutcome& out) {
            const std::string reproduce = withShaderSource(
                reproduceCommand(model, preset, validator, seed.value_or(caseSeed(validator, model, preset)), tier, {},
                                 judgedAt),
                options);
            ValidationResult r = crashResult({validator, model, preset, tier, reproduce, judgedAt, "shader"}, out);
            r.notes.insert(r.notes.begin(), shaderNote(*cases[first].model));
            return r;
        };
        // A child that hung or crashed while the driver made the pipeline would do so again for
        // every validator left: they all fail on that one outcome.
        auto inPipeline = [](const ChildOutcome& out) {
            return out.kind != ChildOutcome::Kind::Exited && out.lastCall.function == kPipelineStep;
        };
        const std::vector<ValidationResult> done = runValidatorsIsolated(
            validators, argv, timeout, "shader worker for " + model + "/" + preset, crashed, inPipeline);
        results.insert(results.end(), done.begin(), done.end());
        first = last;
    }
    return results;
}

int runShaderWorker(int argc, char** argv) {
    try {
        if (argc != kWorkerArguments) {
            std::cerr << "shadecheck __shader-worker: internal use only\n";
            return 2;
        }
        const ShaderRunOptions options = shaderRunOptionsFromJson(nlohmann::json::parse(argv[2]));
        // The parent tells a hang or crash in the driver's pipeline creation (the same for every
        // validator of the shader) from one in a validator by this step.
        PluginCallRecord* step = sharedCallRecordFromEnvironment();
        recordStep(step, kPipelineStep);
        const ModelEntry entry = loadShaderModel(options);
        recordStep(step, "validators");
        runValidatorsInWorker(entry, argv[3], argv[4], argv[5], argv[6], argv[7], [&](ValidationResult& r, Tier) {
            r.reproduce = withShaderSource(r.reproduce, options);
            r.notes.insert(r.notes.begin(), shaderNote(entry));
        });
        return 0;
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
}

}  // namespace shadecheck::runner
