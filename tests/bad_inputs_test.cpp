// Every bad input in tests/bad-inputs/cases.json is refused with its message: the readers in
// process (scene, mesh, MERL, model parameters, JSON report), the commands as child processes
// (shadecheck, shadecheck_scene, scripts/bench-compare). One test per runner, each failure naming its case; no input is modified,
// no output created or clobbered.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <typeinfo>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "measured/merl_file.h"
#include "models/parameters.h"
#include "models/registry.h"
#include "plugin/isolated_process.h"
#include "render/mesh.h"
#include "render/scene.h"
#include "report/json_report.h"
#include "tests/folder_snapshot.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using shadecheck::test::readBytes;
using shadecheck::test::snapshot;
using namespace std::chrono_literals;

struct BadInput {
    std::string name;
    std::string run;  // scene, obj, ply, merl, parameters, report, shadecheck, shadecheck_scene, bench-compare
    std::string input;  // relative to the corpus folder; may be empty
    bool absent = false;  // the input is meant not to exist
    std::vector<std::string> args;
    std::string model;  // parameters: the model whose schema applies
    int exitCode = 2;
    std::vector<std::string> message;  // substrings the message must contain
    std::string fifo;  // made at run time (git cannot hold a FIFO): the input, and {fifo} in args
};

const fs::path kCorpus = BAD_INPUTS_DIR;

std::vector<BadInput> loadCases() {
    std::ifstream in(kCorpus / "cases.json");
    nlohmann::json manifest = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    std::vector<BadInput> cases;
    if (!manifest.is_object() || !manifest.contains("cases")) {
        cases.push_back({"manifest_unreadable", "none", "cases.json", false, {}, {}, 2, {}, {}});
        return cases;
    }
    for (const auto& c : manifest["cases"]) {
        BadInput b;
        b.name = c.value("name", "");
        b.run = c.value("run", "");
        b.input = c.value("input", "");
        b.absent = c.value("absent", false);
        b.args = c.value("args", std::vector<std::string>{});
        b.model = c.value("model", "");
        b.exitCode = c.value("exit", 2);
        b.message = c.value("message", std::vector<std::string>{});
        b.fifo = c.value("fifo", "");
        cases.push_back(b);
    }
    return cases;
}

bool isChildRunner(const std::string& run) {
    return run == "shadecheck" || run == "shadecheck_scene" || run == "bench-compare";
}

std::string substitute(std::string arg, const std::map<std::string, std::string>& values) {
    for (const auto& [key, value] : values)
        for (std::size_t at = arg.find(key); at != std::string::npos; at = arg.find(key, at + value.size()))
            arg.replace(at, key.size(), value);
    return arg;
}

// The error an in-process reader throws for the case, with the exit code the command-line tools
// map it to (shadecheck_scene: SceneError and std::invalid_argument give 2); anything else
// (std::bad_alloc, std::out_of_range, ...) is reported with its type and fails the case.
struct Refusal {
    bool refused = false;
    std::string message;
    std::string wrongType;
};

template <typename Expected, typename Read>
Refusal refusal(Read&& read) {
    Refusal r;
    try {
        read();
    } catch (const Expected& e) {
        r.refused = true;
        r.message = e.what();
    } catch (const std::exception& e) {
        r.refused = true;
        r.message = e.what();
        r.wrongType = typeid(e).name();
    }
    return r;
}

// Checks one case; every failure names it.
void checkCase(const BadInput& c) {
    SCOPED_TRACE("bad-input case " + c.name);
    ASSERT_NE(c.run, "none") << kCorpus / "cases.json" << " is not a JSON object with 'cases'";
    fs::path input = c.input.empty() ? fs::path() : kCorpus / c.input;
    if (!c.input.empty()) {
        ASSERT_EQ(fs::exists(input), !c.absent) << "case " << c.name << ": input " << input;
    }
    // A FIFO nothing writes to: a reader that opens it without checking blocks, and the case
    // ends by ctest's timeout.
    const fs::path fifoFolder = fs::temp_directory_path() / ("shadecheck-fifo-" + std::to_string(::getpid()) + "-" + c.name);
    if (!c.fifo.empty()) {
        fs::remove_all(fifoFolder);
        fs::create_directories(fifoFolder);
        ASSERT_EQ(::mkfifo((fifoFolder / c.fifo).c_str(), 0600), 0) << "case " << c.name;
        if (c.input.empty()) input = fifoFolder / c.fifo;
    }
    struct RemoveFifo {
        const fs::path& folder;
        ~RemoveFifo() { fs::remove_all(folder); }
    } removeFifo{fifoFolder};
    const auto corpusBefore = snapshot(kCorpus);

    std::string message;
    if (isChildRunner(c.run)) {
        const fs::path out = fs::temp_directory_path() / ("shadecheck-bad-input-" + std::to_string(::getpid()) + "-" + c.name);
        fs::remove_all(out);
        fs::create_directories(out);
        const fs::path previous = out / "previous-report.json";
        const std::string previousText = "{\"an earlier report\": \"must survive a refused run\"}\n";
        std::ofstream(previous) << previousText;
        const std::map<std::string, std::string> values = {{"{input}", input.string()},
                                                           {"{out}", out.string()},
                                                           {"{previous}", previous.string()},
                                                           {"{dir}", kCorpus.string()},
                                                           {"{fifo}", (fifoFolder / c.fifo).string()},
                                                           {"{plugins}", TEST_PLUGIN_DIR}};
        std::vector<std::string> argv = {c.run == "shadecheck"         ? SHADECHECK_EXE
                                         : c.run == "shadecheck_scene" ? SHADECHECK_SCENE_EXE
                                                                       : BENCH_COMPARE_SCRIPT};
        for (const auto& a : c.args) argv.push_back(substitute(a, values));
        // A refusal comes before any work: 60 s is far beyond it and still ends a hang.
        const ChildOutcome outcome = runIsolated(argv, 60s);
        ASSERT_EQ(outcome.kind, ChildOutcome::Kind::Exited) << "case " << c.name << ": " << outcome.describe();
        EXPECT_EQ(outcome.exitCode, c.exitCode) << "case " << c.name << "\nstderr: " << outcome.errorOutput;
        message = outcome.errorOutput + outcome.output;
        const auto outBefore = std::map<std::string, std::string>{{"previous-report.json", previousText}};
        EXPECT_EQ(snapshot(out), outBefore) << "case " << c.name << ": an output was created, or the earlier one changed";
        fs::remove_all(out);
    } else {
        Refusal r;
        if (c.run == "scene") r = refusal<render::SceneError>([&] { render::loadScene(input); });
        else if (c.run == "obj") r = refusal<render::MeshError>([&] { render::readObj(input, true); });
        else if (c.run == "ply") r = refusal<render::MeshError>([&] { render::readPly(input, true); });
        else if (c.run == "merl") r = refusal<MerlFileError>([&] { readMerlFile(input); });
        else if (c.run == "report") r = refusal<ReportFormatError>([&] { readJsonReport(input); });
        else if (c.run == "parameters") {
            const ModelEntry* model = findModel(c.model);
            ASSERT_NE(model, nullptr) << "case " << c.name << ": no model '" << c.model << "'";
            r = refusal<ParameterError>([&] { makeParameters(model->schema, c.args); });
        } else {
            FAIL() << "unknown runner '" << c.run << "'";
        }
        EXPECT_TRUE(r.refused) << "case " << c.name << ": the input was accepted";
        EXPECT_TRUE(r.wrongType.empty()) << "case " << c.name << ": refused with " << r.wrongType
                                         << " instead of the reader's error type: " << r.message;
        EXPECT_EQ(c.exitCode, 2) << "case " << c.name << ": in-process refusals are bad input";
        message = r.message;
    }
    ASSERT_FALSE(c.message.empty()) << "case " << c.name << " names no expected message";
    for (const auto& expected : c.message)
        EXPECT_NE(message.find(expected), std::string::npos)
            << "case " << c.name << ": the message lacks \"" << expected << "\"\nmessage: " << message;
    EXPECT_EQ(snapshot(kCorpus), corpusBefore) << "case " << c.name << ": a file of the corpus was created or changed";
}

// The cases of one runner: in this process one after the other, and child processes four at a
// time (shadecheck_scene links OpenImageIO, which costs each process about 0.7 s of start-up).
void checkRunner(const std::string& run) {
    std::vector<BadInput> cases;
    for (const auto& c : loadCases())
        if (c.run == run) cases.push_back(c);
    ASSERT_FALSE(cases.empty()) << "no case runs " << run;
    const bool child = isChildRunner(run);
    const std::size_t batch = child ? 4 : 1;
    for (std::size_t first = 0; first < cases.size(); first += batch) {
        std::vector<std::thread> threads;
        for (std::size_t k = first; k < std::min(cases.size(), first + batch); ++k)
            threads.emplace_back([&cases, k] { checkCase(cases[k]); });
        for (auto& t : threads) t.join();
    }
}

TEST(BadInputs, SceneFilesAreRefusedWithTheJsonPath) { checkRunner("scene"); }
TEST(BadInputs, ObjFilesAreRefusedWithTheLine) { checkRunner("obj"); }
TEST(BadInputs, PlyFilesAreRefusedWithTheLine) { checkRunner("ply"); }
TEST(BadInputs, MerlFilesAreRefusedWithTheByteOffset) { checkRunner("merl"); }
TEST(BadInputs, ModelParametersOutsideTheirRangesAreRefused) { checkRunner("parameters"); }
TEST(BadInputs, TheSceneToolExitsTwoWithTheMessage) { checkRunner("shadecheck_scene"); }
TEST(BadInputs, ShadecheckExitsTwoWithTheMessage) { checkRunner("shadecheck"); }
TEST(BadInputs, ReportShardsAreRefusedWithTheByteOffsetOrPath) { checkRunner("report"); }
TEST(BadInputs, BenchmarkBaselinesAreRefusedBeforeComparePy) { checkRunner("bench-compare"); }

// The baseline checker in scripts/bench-compare accepts the well-formed fixture pair, so the
// refusals above come from the faults put in each file and not from the checker refusing all.
TEST(BadInputs, BenchCompareAcceptsTheGoodFixtures) {
    const std::string bench = (kCorpus / "bench").string();
    const ChildOutcome outcome = runIsolated({BENCH_COMPARE_SCRIPT, "--check-only", "--against", bench + "/good-contender.json",
                                              "--baseline", bench + "/good-baseline.json"},
                                             60s);
    ASSERT_EQ(outcome.kind, ChildOutcome::Kind::Exited) << outcome.describe();
    EXPECT_EQ(outcome.exitCode, 0) << outcome.errorOutput;
    EXPECT_NE(outcome.output.find("are comparable"), std::string::npos) << outcome.output;
}

// The corpus is big enough to mean something, and every case names a distinct file or command.
TEST(BadInputCorpus, HoldsAtLeast250DistinctCases) {
    const auto cases = loadCases();
    EXPECT_GE(cases.size(), 250u);
    std::map<std::string, int> names;
    const std::vector<std::string> runners = {"scene",      "obj",        "ply",
                                              "merl",       "parameters", "report",
                                              "shadecheck", "shadecheck_scene", "bench-compare"};
    for (const auto& c : cases) {
        EXPECT_EQ(++names[c.name], 1) << "case name " << c.name << " is repeated";
        EXPECT_NE(std::find(runners.begin(), runners.end(), c.run), runners.end())
            << "case " << c.name << " has an unknown runner '" << c.run << "'";
    }
}

}  // namespace
}  // namespace shadecheck
