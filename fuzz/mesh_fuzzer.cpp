// libFuzzer target: the OBJ or PLY reader (SHADECHECK_FUZZ_PLY picks PLY) refuses any text with
// MeshError and never crashes, hangs, leaks or trips a sanitizer. The first byte's low bit picks
// smooth shading, so both normal paths are exercised.
#include <cstddef>
#include <cstdint>
#include <string>

#include "render/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool smooth = size > 0 && (data[0] & 1) != 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
#if SHADECHECK_FUZZ_PLY
        shadecheck::render::parsePly(text, "fuzz.ply", smooth);
#else
        shadecheck::render::parseObj(text, "fuzz.obj", smooth);
#endif
    } catch (const shadecheck::render::MeshError&) {
        // the documented refusal; any other exception escapes and is reported as a crash
    }
    return 0;
}
