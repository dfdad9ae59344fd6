#include "validators/albedo.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "models/rng.h"
#include "validators/directions.h"
#include "validators/sample_block.h"

namespace shadecheck {

std::vector<double> albedoSweepDegrees(Tier tier) {
    std::vector<double> degrees;
    if (tier == Tier::Quick) {
        for (int d = 0; d <= 75; d += 15) degrees.push_back(d);
        for (double d : {85.0, 89.0, 89.9}) degrees.push_back(d);
    } else {
        for (int i = 0; i <= 35; ++i) degrees.push_back(2.5 * i);
        for (double d : {89.0, 89.5, 89.9, 89.99}) degrees.push_back(d);
    }
    return degrees;
}

AlbedoPoint estimateAlbedo(const ModelHandle& model, double thetaDegrees, double phiDegrees,
                           std::uint64_t seed, std::uint64_t samples) {
    AlbedoPoint p;
    p.thetaDegrees = thetaDegrees;
    p.phiDegrees = phiDegrees;
    p.wo = directionAtDegrees(thetaDegrees, phiDegrees);
    p.samples = samples;
    constexpr std::uint64_t kBlocks = 64;
    struct Partial {
        double sum[3] = {0, 0, 0}, sumSquares[3] = {0, 0, 0};
        bool finite = true;
    };
    std::vector<Partial> partials(kBlocks);
    tbb::parallel_for(std::uint64_t(0), kBlocks, [&](std::uint64_t block) {
        Partial& part = partials[block];
        std::uint64_t begin = samples * block / kBlocks, end = samples * (block + 1) / kBlocks;
        for (const auto& s : drawSampleBlock(model, p.wo, seed, begin, end)) {
            if (!s) continue;
            for (int c = 0; c < 3; ++c) {
                double w = s->weight[c];
                if (!std::isfinite(w)) part.finite = false;
                part.sum[c] += w;
                part.sumSquares[c] += w * w;
            }
        }
    });
    for (const Partial& part : partials) {
        p.finite = p.finite && part.finite;
        for (int c = 0; c < 3; ++c) {
            p.sum[c] += part.sum[c];
            p.sumSquares[c] += part.sumSquares[c];
        }
    }
    for (int c = 0; c < 3; ++c) p.mean[c] = p.sum[c] / static_cast<double>(samples);
    return p;
}

}  // namespace shadecheck
