// The povray integrator's direct light at the first hits of a packet of primary rays on SIMD
// double batches: each light's direction and distance, one shadow packet per light, and the
// finish's own lightRadiance (models/povray_finish.h) with the batch type, every lane at once.
// Built once per ISA (render/packet_lighting_kernels.cpp) and reached through this table, which
// names no SIMD type. The arithmetic is the scalar path's, operation for operation; pow and acos
// are xsimd's, or repeated squaring for a whole exponent the chunk shares (powSharedExponent),
// within a few double ulps of libm's, so a pixel may differ from the one-ray path by one float
// step. Internal to PovrayIntegrator.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "models/isa.h"
#include "models/povray_finish.h"
#include "render/povray_integrator.h"

namespace shadecheck::render {

struct PacketLightingInputs {
    std::span<const Light> lights;
    std::span<const PovrayFinish<double>> finishes;  // per object
    std::span<const Vec3d> constantHalfVectors;      // empty, or one per light (distant approximation)
    const RayTracer* tracer = nullptr;
    bool shadows = true;     // the scene has shadow-casting lights (kShadows)
    bool reflection = true;  // some finish reflects (kReflection): the surfaces are wanted
};

struct PacketLightingKernels {
    // Reads scratch.hits for the lanes set in `shaded` (which all hit); writes scratch.direct (the
    // sum over unshadowed lights) for them, and scratch.surfaces where inputs.reflection is set. Lights with spot or
    // fade attenuation are not handled (the integrator shades those scenes lane by lane).
    using DirectLight = void (*)(const PacketLightingInputs& inputs, const RayPacket& packet, std::uint32_t shaded,
                                 PovrayIntegrator::PacketScratch& scratch);
    std::array<DirectLight, 8> directLight;  // indexed by termsIndex

    static constexpr std::size_t termsIndex(PovrayTermsUsed used) {
        return (used.brilliance ? 1u : 0u) | (used.highlights ? 2u : 0u) | (used.metallic ? 4u : 0u);
    }
};

// Defined by the translation unit built for `isa` (sse2, sse4.2, avx2, avx512).
template <Isa isa>
const PacketLightingKernels& packetLightingKernels();

// The kernels `isa` runs (kernelIsa).
const PacketLightingKernels& packetLightingKernelsFor(Isa isa);

}  // namespace shadecheck::render
