// libFuzzer target: the scene parser refuses any text with SceneError and never crashes, hangs,
// leaks or trips a sanitizer. Mesh files are looked up in fuzz/meshes (SHADECHECK_FUZZ_MESH_DIR).
#include <cstddef>
#include <cstdint>
#include <string>

#include "render/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        shadecheck::render::parseScene(text, "fuzz.json", SHADECHECK_FUZZ_MESH_DIR);
    } catch (const shadecheck::render::SceneError&) {
        // the documented refusal; any other exception escapes and is reported as a crash
    }
    return 0;
}
