// shadecheck: validate, compare and report on reflection models.
//
// Exit codes: 0 all verdicts as expected, 1 a verdict failed, 2 bad input or usage, 3 internal
// error. With no subcommand it runs the main job (`report`) on built-in defaults.
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <filesystem>
#include <optional>
#include <iostream>
#include <string>

#include "cli/isa_option.h"
#include "cli/seed_option.h"
#include "io/exit_status.h"
#include "models/isa.h"
#include "runner/bench.h"
#include "runner/list.h"
#include "runner/main_job.h"
#include "runner/merge.h"
#include "runner/plugin_runner.h"
#include "runner/scene_jobs.h"
#include "runner/validate.h"

namespace {

std::filesystem::path selfPath(const char* argv0) {
    std::error_code error;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::path(argv0) : exe;
}

// A count the user gives (jobs, samples, pins): 1 to 2^20, so that a refusal states a short range
// (CLI11's PositiveNumber states one up to 1.8e308 in 300 digits).
const CLI::Range kCount(1, 1 << 20);

// --json, --junit, --markdown and --html: where a subcommand writes its reports.
void addReportOutputs(CLI::App& command, shadecheck::runner::OutputOptions& outputs) {
    command.add_option("--json", outputs.json, "Write the JSON report here");
    command.add_option("--junit", outputs.junit, "Write JUnit XML here");
    command.add_option("--markdown", outputs.markdown, "Write a Markdown summary here");
    command.add_option("--html", outputs.html, "Write the HTML report folder here");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "__plugin-worker") return shadecheck::runner::runPluginWorker(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "__shader-worker") return shadecheck::runner::runShaderWorker(argc, argv);

    CLI::App app{"shadecheck: a physically-verified shading test suite and benchmark harness.\n"
                 "With no subcommand: validate every built-in model, compare every reference scene, and write\n"
                 "the HTML report to shadecheck-report/ (the same as `shadecheck report`)."};
    app.require_subcommand(0, 1);

    int jobs = 0;  // 0: one per core
    std::string isa;  // empty: SHADECHECK_ISA, else native

    shadecheck::runner::ListOptions listOptions;
    CLI::App* list = app.add_subcommand(
        "list", "List every built-in model with its claims and presets, evaluating each preset.\n"
                "Example: shadecheck list --model phong-normalized");
    list->add_option("--model", listOptions.model, "Only this model");
    list->add_flag("!--no-eval", listOptions.evaluate, "Only list, do not evaluate the presets");

    shadecheck::runner::ValidateOptions v;
    CLI::App* validate = app.add_subcommand(
        "validate", "Run the property validators on built-in models or a plugin's, and write reports.\n"
                    "Examples: shadecheck validate --model phong-lecture --preset typical --validator reciprocity\n"
                    "          shadecheck validate --plugin ./libmine.so --junit results.xml");
    validate->add_option("--model", v.selection.model, "Only this model (default: all)");
    validate->add_option("--preset", v.selection.preset, "Only this preset (default: all)");
    validate->add_option("--validator", v.selection.validator, "Only this validator (default: all)");
    validate->add_option("--tag", v.selection.tag, "Only models with this tag (e.g. microfacet, diffuse, lecture)");
    shadecheck::cli::addSeedOption(*validate, v.seed, "Seed (default: derived from validator, model, preset)");
    validate->add_option("--tier", v.tier, "quick (default) or full");
    validate->add_option("--precision", v.precision,
                         "The precision the models compute in, which every tolerance scales with: float64, float32 "
                         "or float16. Built-in models: that instantiation (float64 default; float16 not yet). A plugin: "
                         "declared for each of its models (default: what each declares, float64 for ABI version 1)");
    validate->add_option("--shard", v.shard, "Run shard i of n (i/n, 1-based); GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS work too");
    validate->add_option("--plugin", v.plugin, "Validate the models of this plugin library (shadecheck/plugin.h)");
    validate->add_option("--plugin-timeout", v.pluginTimeoutSeconds, "Seconds a plugin or shader child process may take (default 120; a shader's runs all validators of one preset)");
    validate->add_option("--plugin-memory", v.pluginMemoryMiB,
                         "MiB of address space a plugin child process may use (default 8192); an allocation beyond "
                         "it fails in the plugin");
    addReportOutputs(*validate, v.outputs);
    validate->add_flag("--verbose", v.verbose, "Print notes, measures and curves");
    validate->add_option("--reference", v.differential.reference,
                         "Also compare --model/--plugin with this built-in model (the differential check)\n"
                         "Example: shadecheck validate --plugin ./libmine.so --reference cook-torrance-ggx-smith-correlated-schlick "
                         "--map 'alpha=roughness^2'");
    validate->add_option("--map", v.differential.map,
                         "Reference parameters from the candidate's: 'alpha=roughness^2, eta=1.5' (+ - * / ^ sqrt( ));\n"
                         "unmapped ones take the candidate's parameter of the same name, else the reference's default");
    validate->add_option("--reference-table", v.differential.referenceTable, "Compare with a MERL .binary table instead");
    validate->add_option("--reference-values", v.differential.referenceValues,
                         "Compare with pinned reference values (JSON, docs/report-schema.md) instead");
    validate->add_option("--write-reference-values", v.differential.writeReferenceValues,
                         "Write the reference values of --model/--plugin to this JSON file and exit");
    validate->add_option("--pin-count", v.differential.pinCount,
                         "--write-reference-values: direction pairs per parameter setting, half of them grazing, "
                         "evenly spread over the grid (default 64; more than the grid's ~1100 writes all)")
        ->check(kCount);
    validate->add_option("--diff-tolerance", v.differential.tolerance,
                         "Relative tolerance of the differential check per unit of condition (default 64 roundings of the "
                         "candidate's precision: 3.8e-6 for float64 and float32, 0.031 for float16)");
    validate->add_flag("--diff-eval-only", v.differential.evalOnly, "Differential check: compare eval only, not pdf and sampling");

    validate->add_option("--brdf-explorer", v.shader.brdfExplorer,
                         "Validate this BRDF Explorer .brdf file instead, compiled to SPIR-V and run on Vulkan\n"
                         "Example: shadecheck validate --brdf-explorer ggx.brdf --claims reciprocal,energy-conserving,isotropic");
    validate->add_option("--glsl", v.shader.glsl,
                         "Validate this GLSL file instead (vec3 eval(vec3 wi, vec3 wo), optionally pdf and sampleBrdf; "
                         "parameters, presets and claims in FILE.json beside it: examples/glsl/README.md)\n"
                         "Example: shadecheck validate --glsl examples/glsl/ggx.glsl");
    validate->add_option("--hlsl", v.shader.hlsl,
                         "Validate this HLSL file instead (float3 eval(float3 wi, float3 wo), optionally pdf and sampleBrdf; "
                         "FILE.json as for --glsl), compiled by glslang's HLSL front end\n"
                         "Example: shadecheck validate --hlsl examples/hlsl/ggx.hlsl");
    validate->add_option("--claims", v.shader.claims,
                         "--brdf-explorer: the properties the file claims (reciprocal, energy-conserving, isotropic, delta; "
                         "default none: every property is reported as XFAIL or XPASS)");
    validate->add_option("--vulkan-device", v.shader.vulkanDevice,
                         "--brdf-explorer, --glsl, --hlsl: the Vulkan device, by index or by name (default: lavapipe, the CPU device)");
    validate->add_option("--jobs", jobs, "Cases run at once (default: one per core)")->check(kCount);

    shadecheck::runner::RenderOptions renderOptions;
    CLI::App* render = app.add_subcommand(
        "render", "Render a scene (docs/scene-format.md) with shadecheck's Embree renderer.\n"
                  "Example: shadecheck render references/04_phong/scene.json phong.png --size 256 256");
    render->add_option("scene", renderOptions.scene, "The scene.json")->required();
    render->add_option("output", renderOptions.output, "The image to write: .exr (linear) or .png (sRGB)")->required();
    render->add_option("--size", renderOptions.size, "Width and height (default: the scene's)")->expected(2);
    render->add_option("--integrator", renderOptions.integrator, "povray (default), direct or furnace");
    render->add_option("--samples", renderOptions.samples, "Samples per pixel of the furnace integrator (default 256)")
        ->check(kCount);
    render->add_flag("--distant-approximation", renderOptions.distantApproximation,
                     "The lecture's distant light and viewer: one constant half vector H");
    render->add_option("--scene-tool", renderOptions.sceneTool, "The shadecheck_scene executable (default: the built one)");
    shadecheck::cli::addIsaOption(*render, isa);

    shadecheck::runner::CompareOptions compareOptions;
    CLI::App* compare = app.add_subcommand(
        "compare", "Render reference scenes with the povray integrator and compare them with POV-Ray's renders.\n"
                   "Examples: shadecheck compare                                   # every reference scene\n"
                   "          shadecheck compare references/04_phong --html phong-report\n"
                   "          shadecheck compare my/scene.json --reference-image my/povray.exr");
    compare->add_option("scenes", compareOptions.scenes, "Scene folders or scene.json files (default: every reference scene)");
    compare->add_option("--reference-image", compareOptions.referenceImage, "With one scene: POV-Ray's render to compare with");
    compare->add_option("--references", compareOptions.references, "Folder of reference scenes (default: the built-in ones)");
    compare->add_option("--scene-tool", compareOptions.sceneTool, "The shadecheck_scene executable (default: the built one)");
    addReportOutputs(*compare, compareOptions.outputs);
    compare->add_option("--jobs", jobs, "Scenes compared at once (default: one per core)")->check(kCount);
    shadecheck::cli::addIsaOption(*compare, isa);

    shadecheck::runner::BenchOptions benchOptions;
    CLI::App* bench = app.add_subcommand(
        "bench", "Run the Google Benchmark suites (JSON output), or with --trade the speed/accuracy trade runner:\n"
                 "error and time of every variant per axis, and the Pareto front.\n"
                 "Examples: shadecheck bench --filter 'blinn-phong.*/eval' --json bench.json\n"
                 "          shadecheck bench --trade --json trade.json && shadecheck report --trade trade.json\n"
                 "          shadecheck bench --all --json everything.json   # suites, trade, renderer vs POV-Ray, scaling");
    bench->add_option("--filter", benchOptions.filter, "Only benchmarks matching this regex (suites) / axes containing it (trade)");
    bench->add_flag("--trade", benchOptions.trade, "Run the speed/accuracy trade runner (instead of the suites)");
    bench->add_flag("--suites", benchOptions.suites, "With --trade: run the suites as well");
    bench->add_flag("--render", benchOptions.render,
                    "Also time the renderer against POV-Ray (shadecheck_bench_render) and the scaling fits (shadecheck_bench_scaling)");
    bench->add_flag("--all", benchOptions.all, "Everything: the suites, the trade runner, the renderer and the scaling fits");
    bench->add_flag("--quick", benchOptions.quick, "Short runs: trade --quick, suites with --benchmark_min_time=0.01");
    bench->add_option("--suite", benchOptions.only, "Only this suite executable (repeatable; default: every one the CPU runs)");
    bench->add_option("--bench-dir", benchOptions.benchDir, "Folder of the benchmark executables (default: the built ones)");
    bench->add_option("--references", benchOptions.references, "Reference scenes for the trade's render axes");
    bench->add_option("--json", benchOptions.json, "Write the combined results here");
    shadecheck::cli::addIsaOption(*bench, isa);

    shadecheck::runner::ReportOptions r;
    CLI::App* report = app.add_subcommand(
        "report", "The main job: validate every built-in model, compare every reference scene with POV-Ray,\n"
                  "write the HTML report with report.json, junit.xml and summary.md.\n"
                  "Example: shadecheck report --out shadecheck-report --tier quick");
    report->add_option("--out", r.out, "Report folder (default shadecheck-report)");
    report->add_option("--tier", r.tier, "quick (default) or full");
    shadecheck::cli::addSeedOption(*report, r.seed, "Seed (default: derived per case)");
    report->add_option("--shard", r.shard, "Run shard i of n (i/n, 1-based)");
    report->add_flag("!--no-scenes", r.scenes, "Skip the reference scene comparisons");
    report->add_option("--references", r.references, "Folder of reference scenes (default: the source tree's references/)");
    report->add_option("--scene-tool", r.sceneTool, "The shadecheck_scene executable (default: the built one)");
    report->add_option("--trade", r.trade, "Plot this speed/accuracy trade JSON (from shadecheck bench --trade --json FILE)");
    report->add_option("--jobs", jobs, "Cases run at once (default: one per core)")->check(kCount);
    shadecheck::cli::addIsaOption(*report, isa);
    std::vector<std::filesystem::path> mergeFiles;
    report->add_option("--merge", mergeFiles,
                       "Merge these shard JSON reports into one report instead (checks they cover the suite once)\n"
                       "Example: shadecheck report --merge shard-*.json --out merged-report");

    // An empty value names nothing: `--model ''` or `--json ''` (a shell variable left unset)
    // would silently mean "every model" or "no report". Every option that takes a value refuses one.
    const CLI::Validator nonEmpty(
        [](std::string& value) { return value.empty() ? "an empty value names nothing (give one, or leave the option out)" : ""; },
        "", "NONEMPTY");
    for (CLI::App* command : app.get_subcommands({}))
        for (CLI::Option* option : command->get_options())
            if (option->get_items_expected_min() > 0) option->check(nonEmpty);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (const auto refused =
            shadecheck::exitCodeIfItThrows("shadecheck", std::cerr, [&] { shadecheck::cli::applyIsaOption(isa); }))
        return *refused;
    std::optional<tbb::global_control> threads;
    if (jobs > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(jobs));
    try {
        if (list->parsed()) return shadecheck::runner::runList(listOptions, std::cout);
        if (bench->parsed()) return shadecheck::runner::runBench(benchOptions, std::cout, std::cerr);
        if (validate->parsed()) return shadecheck::runner::runValidate(v, selfPath(argv[0]), std::cout, std::cerr);
        if (render->parsed()) return shadecheck::runner::runRender(renderOptions, std::cerr);
        if (compare->parsed()) return shadecheck::runner::runCompare(compareOptions, std::cout, std::cerr);
        if (!mergeFiles.empty()) return shadecheck::runner::runMerge(mergeFiles, r.out, std::cout, std::cerr);
        return shadecheck::runner::runReport(r, std::cout, std::cerr);
    } catch (...) {
        return shadecheck::reportFailure("shadecheck", std::cerr);
    }
}
