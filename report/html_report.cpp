#include "report/html_report.h"

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

// How data.js begins: the page reads the report from this global.
constexpr std::string_view kDataPrefix = "window.SHADECHECK_REPORT = ";

namespace fs = std::filesystem;

constexpr const char* kVendorFiles[] = {"vega.min.js", "vega-lite.min.js", "vega-embed.min.js"};
constexpr const char* kPageFiles[] = {"index.html", "app.js", "style.css"};

std::string dataScript(const HtmlReportInput& input) {
    nlohmann::json lobes = nlohmann::json::array();
    for (const auto& m : input.lobes) {
        nlohmann::json slices = nlohmann::json::array();
        for (const auto& s : m.slices)
            slices.push_back({{"thetaIncidentDegrees", s.thetaIncidentDegrees},
                              {"thetaOutDegrees", s.thetaOutDegrees},
                              {"f", s.f}});
        lobes.push_back({{"model", m.model}, {"preset", m.preset}, {"slices", slices}});
    }
    nlohmann::json images = nlohmann::json::array();
    for (const auto& img : input.images)
        images.push_back({{"group", img.group}, {"caption", img.caption}, {"file", "images/" + img.file.filename().string()}});
    return std::string(kDataPrefix) + toJsonText(input.report) + ";\nwindow.SHADECHECK_LOBES = " + lobes.dump() +
           ";\nwindow.SHADECHECK_IMAGES = " + images.dump() +
           ";\nwindow.SHADECHECK_TRADE = " + (input.tradeJson.empty() ? std::string("null") : input.tradeJson) + ";\n";
}

void copyInto(const fs::path& from, const fs::path& to) {
    std::error_code error;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, error);
    if (error) throw FileWriteError("cannot copy '" + from.string() + "' to '" + to.string() + "': " + error.message());
}

// A report folder written before folders carried io's kWrittenByShadecheck marker is recognised by
// its layout (index.html, report.json, and the data.js this writer starts with its own prefix)
// and marked, so that it is replaced like any report shadecheck wrote. Anything else stays the
// user's.
void adoptEarlierReport(const fs::path& folder) {
    std::error_code error;
    if (!fs::is_directory(fs::symlink_status(folder, error)) || fs::exists(folder / kWrittenByShadecheck, error)) return;
    if (!fs::is_regular_file(folder / "index.html", error) || !fs::is_regular_file(folder / "report.json", error)) return;
    std::ifstream data(folder / "data.js", std::ios::binary);
    std::string head(kDataPrefix.size(), '\0');
    data.read(head.data(), static_cast<std::streamsize>(head.size()));
    if (!data || head != kDataPrefix) return;
    std::ofstream(folder / kWrittenByShadecheck).flush();
}

}  // namespace

void checkHtmlReportReplaceable(const fs::path& outputDir) {
    adoptEarlierReport(outputDir);
    checkReplaceable(outputDir, Replaced::Folder);
}

void writeHtmlReport(const HtmlReportInput& input, const fs::path& outputDir) {
    for (const char* name : kVendorFiles)
        if (!fs::exists(input.assetsDir / "vendor" / name))
            throw FileWriteError("report assets are incomplete: '" + (input.assetsDir / "vendor" / name).string() +
                                 "' is missing (run scripts/install-deps, then rebuild)");
    adoptEarlierReport(outputDir);
    // Staged whole, then swapped in: there is a moment with no report at the path, never one with
    // a half-written report.
    replaceAtomically(outputDir, Replaced::Folder, [&](const fs::path& staging) {
        fs::create_directories(staging / "vendor");
        fs::create_directories(staging / "images");
        for (const char* name : kVendorFiles) copyInto(input.assetsDir / "vendor" / name, staging / "vendor" / name);
        for (const char* name : kPageFiles) copyInto(input.assetsDir / name, staging / name);
        for (const auto& img : input.images) copyInto(img.file, staging / "images" / img.file.filename());
        writeFileAtomically(staging / "data.js", dataScript(input));
        writeFileAtomically(staging / "report.json", toJsonText(input.report));
    });
}

fs::path defaultReportAssetsDir() {
    if (const char* env = std::getenv("SHADECHECK_ASSETS")) return env;
    std::error_code error;
    fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        fs::path installed = exe.parent_path().parent_path() / "share" / "shadecheck" / "report";
        if (fs::exists(installed / "index.html")) return installed;
    }
    return SHADECHECK_BUILD_ASSETS_DIR;
}

}  // namespace shadecheck
