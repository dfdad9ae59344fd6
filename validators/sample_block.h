// The samples i ∈ [begin, end) of a seeded draw, taken in one batch (ModelHandle::sampleBatch): a
// shader draws them in one dispatch instead of one each. Sample i uses CounterRng(seed, i), its
// uniform pair first and then the lobe choice, so that the samples do not depend on the blocking.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "models/model_handle.h"
#include "models/rng.h"

namespace shadecheck {

inline std::vector<std::optional<BrdfSample<double>>> drawSampleBlock(const ModelHandle& model, const Vec3<double>& wo,
                                                                      std::uint64_t seed, std::uint64_t begin,
                                                                      std::uint64_t end) {
    std::vector<Vec2<double>> u(end - begin);
    std::vector<double> uLobe(end - begin);
    for (std::uint64_t i = begin; i < end; ++i) {
        CounterRng rng(seed, i);
        u[i - begin] = rng.uniform2<double>();
        uLobe[i - begin] = rng.uniform<double>();
    }
    return model.sampleBatch(wo, u, uLobe);
}

}  // namespace shadecheck
