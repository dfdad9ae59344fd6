// A built-in model's handle whose evalBatch runs the model's SIMD kernel when it is judged in
// float32, so that the validators judge the code the batch benchmarks time.
#pragma once

#include "models/isa.h"
#include "models/model_handle.h"
#include "models/registry.h"

namespace shadecheck {

// `handle` (made by `entry`, a built-in model with batch kernels, judged in float32) evaluating its
// batches on `isa`'s kernel; any other handle, and every other call, as it was. The kernels equal the
// scalar float instantiation to the bit except where they call xsimd::pow for std::pow
// (batchCallsLibraryPow). Throws IsaError when the CPU lacks `isa`.
ModelHandle withSimdBatches(const ModelEntry& entry, ModelHandle handle, Isa isa = selectedIsa());

}  // namespace shadecheck
