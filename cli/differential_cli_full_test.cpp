// The slower half of `shadecheck validate --reference...` as a user runs it (full tier): the
// wrong-but-valid GGX plugins pass every property validator, a MERL table as the reference, and
// a pinned file of the whole direction grid.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"
#include "measured/merl_file.h"
#include "models/registry.h"
#include "report/reference_values_file.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using test::runShadecheck;

std::string ggx(const char* kind) { return std::string(TEST_PLUGIN_DIR) + "/ggx_plugin_" + kind + ".so"; }

class DifferentialCliFull : public test::CommandTest {};

// What makes them wrong-but-valid: every property validator passes them at their typical preset
// (cli/differential_cli_test.cpp shows the differential check failing them).
TEST_F(DifferentialCliFull, PropertyValidatorsPassTheWrongPlugins) {
    for (const char* kind : {"unsquared", "schlick4"}) {
        ChildOutcome properties = runShadecheck({"validate", "--plugin", ggx(kind), "--preset", "typical"});
        EXPECT_EQ(properties.exitCode, 0) << kind << "\n" << properties.output << properties.errorOutput;
    }
}

TEST_F(DifferentialCliFull, MerlTableReference) {
    // A coarse table of Oren-Nayar's typical preset: the model itself passes within the table's
    // interpolation error; Lambert (no retro-reflection) does not.
    const ModelEntry* orenNayar = findModel("oren-nayar");
    ASSERT_NE(orenNayar, nullptr);
    const fs::path table = dir_ / "oren-nayar.binary";
    writeMerlFile(table, MerlBrdf::synthesize(orenNayar->create(orenNayar->findPreset("typical")->values), {30, 30, 60}));
    ChildOutcome same = runShadecheck({"validate", "--model", "oren-nayar", "--reference-table", table.string(),
                                       "--validator", "differential"});
    EXPECT_EQ(same.exitCode, 0) << same.output << same.errorOutput;
    ChildOutcome lambert = runShadecheck({"validate", "--model", "lambert", "--reference-table", table.string(),
                                          "--validator", "differential"});
    EXPECT_EQ(lambert.exitCode, 1) << lambert.output << lambert.errorOutput;
    ChildOutcome mapped = runShadecheck({"validate", "--model", "lambert", "--reference-table", table.string(), "--map",
                                         "kd=1"});
    EXPECT_EQ(mapped.exitCode, 2);
}

// A --pin-count larger than the grid pins every compared pair, and the model reproduces them.
TEST_F(DifferentialCliFull, PinningTheWholeGrid) {
    const fs::path pinned = dir_ / "all.json";
    ChildOutcome write = runShadecheck({"validate", "--model", "oren-nayar", "--preset", "typical",
                                        "--write-reference-values", pinned.string(), "--pin-count", "100000"});
    ASSERT_EQ(write.exitCode, 0) << write.output << write.errorOutput;
    const std::size_t records = readReferenceValues(pinned).size();
    EXPECT_GT(records, 1000u);  // the quick grid: 14 × 14 cosines × 5 azimuths, random and near-mirror pairs
    ChildOutcome same = runShadecheck({"validate", "--model", "oren-nayar", "--reference-values", pinned.string(),
                                       "--validator", "differential"});
    EXPECT_EQ(same.exitCode, 0) << same.output << same.errorOutput;
}

}  // namespace
}  // namespace shadecheck
