// Reference values pinned by a team for its production shader: records of (model, parameters,
// wi, wo, value) that a candidate must reproduce. The comparison uses the differential check's
// relative error and tolerance (validators/differential.h), with the candidate's own condition,
// since there is no reference formula to take it from.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "models/registry.h"
#include "validators/differential.h"

namespace shadecheck {

struct PinnedValue {
    std::string model;
    ParameterSet parameters;  // may leave parameters out: they take the model's defaults
    Vec3<double> wi, wo;
    Rgb<double> value;
    std::string where;  // where the record came from, for messages: "pinned.json: $.records[3]"
};

// Direction pairs pinned per parameter setting by default: a file of a few hundred records that a
// reviewer can read, still reaching grazing angles.
inline constexpr std::size_t kDefaultPinCount = 64;

// `count` of the differential check's direction pairs (all of them when count is larger): half
// from the grazing pairs (cosθi or cosθo ≤ kGrazingPinCosine), half from the others, each half
// evenly spread over the grid's order (cosθi, then cosθo, then azimuth; then random and
// near-mirror pairs), so the picks cover every row of the grid and both ends of the list.
inline constexpr double kGrazingPinCosine = 1e-2;
std::vector<std::pair<Vec3<double>, Vec3<double>>> pinnedPairs(Tier tier, std::uint64_t seed, std::size_t count);

// The candidate's values at every preset of `presets` over pinnedPairs(tier, seed, count): a file
// of these pins the model's current numbers.
std::vector<PinnedValue> pinValues(const ModelEntry& model, const std::vector<const Preset*>& presets, Tier tier,
                                   std::uint64_t seed, std::size_t count = kDefaultPinCount);

// Compares the candidate with the records naming it. Throws ParameterError naming the record when
// its parameters are not the candidate's (unknown, outside the range), and when no record names
// the candidate (the message lists the models the records name).
ValidationResult compareWithPinnedValues(const ModelEntry& candidate, const std::vector<PinnedValue>& values,
                                         const DifferentialConfig& config);

}  // namespace shadecheck
