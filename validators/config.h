// What a validator is told: the tier, the seed its cases derive from, and a sample-count scale
// (10 on the statistical re-run).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace shadecheck {

// quick: the CI tier run on every change; full: more samples, finer grids, more incidences.
enum class Tier { Quick, Full };

const char* toString(Tier t);
bool parseTier(std::string_view text, Tier& tier);

// How much of something (samples, direction pairs, bins) each tier takes: each validator names its
// counts once as constants, so its file says what the quick and the full tier do.
template <typename T>
struct PerTier {
    T quick;
    T full;
    constexpr T operator()(Tier tier) const { return tier == Tier::Full ? full : quick; }
};

struct ValidatorConfig {
    Tier tier = Tier::Quick;
    std::uint64_t seed = 0;
    double sampleScale = 1.0;
    // The preset claims to lose no energy (the white furnace must give 1).
    bool lossless = false;
    // The model's "typical" preset: the strict chi-square runs here even in the quick tier.
    bool strict = false;
};

}  // namespace shadecheck
