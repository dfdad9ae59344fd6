#include "runner/install_layout.h"

namespace shadecheck::runner {

namespace fs = std::filesystem;

fs::path executableDir() {
    std::error_code error;
    fs::path exe = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::path() : exe.parent_path();
}

fs::path defaultReferencesDir() {
    fs::path installed = executableDir().parent_path() / "share" / "shadecheck" / "references";
    if (fs::is_directory(installed)) return installed;
    return SHADECHECK_REFERENCES_DIR;
}

fs::path defaultSceneTool() {
    fs::path beside = executableDir() / "shadecheck_scene";
    if (fs::exists(beside)) return beside;
    return SHADECHECK_SCENE_TOOL;
}

}  // namespace shadecheck::runner
