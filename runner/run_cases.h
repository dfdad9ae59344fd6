// Selecting and running suite cases for `validate` and `report`: by model, preset and validator
// name, split by shard, run in parallel with the results in enumeration order, and a progress
// line on a terminal (quiet in CI logs).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "runner/shard.h"
#include "validators/suite.h"

namespace shadecheck::runner {

struct Selection {
    std::string model;      // empty: all
    std::string preset;     // empty: all
    std::string validator;  // empty: all
    std::string tag;        // empty: all; else only models carrying this tag ("microfacet", "lecture", ...)
};

// The --tier and --shard options of validate and report (an empty --shard: the GoogleTest
// variables, else the whole suite). Throw std::invalid_argument, bad usage, naming the option and
// the value.
Tier tierOption(const std::string& text);
Shard shardOption(const std::string& text);

// The built-in cases the selection names, in registry order; nullopt with a message naming the
// unknown name and the known ones.
std::optional<std::vector<SuiteCase>> selectBuiltinCases(const Selection& selection, std::string& error);

// The same over `models` (which must outlive the cases), `kind` naming them in messages
// ("built-in model", "model of ggx.brdf").
std::optional<std::vector<SuiteCase>> selectCases(const std::vector<ModelEntry>& models, const std::string& kind,
                                                  const Selection& selection, std::string& error);

// Keeps case k when the shard owns k.
std::vector<SuiteCase> shardCases(const std::vector<SuiteCase>& cases, const Shard& shard);

// Runs every case (in parallel), returning results in the order of `cases`. With a terminal on
// `progress`, shows "case i of n, elapsed, estimate".
std::vector<ValidationResult> runCases(const std::vector<SuiteCase>& cases, Tier tier,
                                       std::optional<std::uint64_t> seed, std::optional<DeclaredPrecision> precision,
                                       std::ostream& progress, bool terminal);

// Whether standard error is a terminal and CI is not set.
bool progressWanted();

}  // namespace shadecheck::runner
