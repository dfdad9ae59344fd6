#include "report/html_report.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "models/registry.h"
#include "io/atomic_file.h"
#include "report/test_report.h"
#include "report/trade_document.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

class HtmlReport : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadecheck-html-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    HtmlReportInput input() const {
        HtmlReportInput in;
        in.report = testing::sampleReport();
        ValidationResult phongResult = in.report.results.front();
        phongResult.model = "phong-normalized";
        in.report.results.push_back(phongResult);
        const ModelEntry* phong = findModel("phong-normalized");
        in.lobes.push_back(lobeSlices(phong->create(phong->presets.front().values), "typical"));
        in.assetsDir = defaultReportAssetsDir();
        return in;
    }
    fs::path dir_;
};

TEST_F(HtmlReport, WritesASelfContainedFolder) {
    fs::path out = dir_ / "report";
    writeHtmlReport(input(), out);
    for (const char* f : {"index.html", "app.js", "style.css", "data.js", "report.json", "vendor/vega.min.js",
                          "vendor/vega-lite.min.js", "vendor/vega-embed.min.js"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    std::string html = readAll(out / "index.html");
    EXPECT_EQ(html.find("http://"), std::string::npos) << "nothing may load from the network";
    EXPECT_EQ(html.find("https://"), std::string::npos);
    std::string data = readAll(out / "data.js");
    EXPECT_NE(data.find("window.SHADECHECK_REPORT = {"), std::string::npos);
    EXPECT_NE(data.find("\"model\":\"phong-normalized\""), std::string::npos);
}

TEST_F(HtmlReport, ReplacesAnOldReportWholeAndKeepsItWhenWritingFails) {
    fs::path out = dir_ / "report";
    writeHtmlReport(input(), out);
    writeFileAtomically(out / "marker", "old");
    HtmlReportInput broken = input();
    broken.assetsDir = dir_ / "no-assets";
    EXPECT_THROW(writeHtmlReport(broken, out), FileWriteError);
    EXPECT_EQ(readAll(out / "marker"), "old") << "a failed write leaves the old report untouched";
    writeHtmlReport(input(), out);
    EXPECT_FALSE(fs::exists(out / "marker")) << "a successful write replaces the folder whole";
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
    EXPECT_EQ(entries, 1) << "no staging or backup folder left behind";
}

// A page as headless Chromium (installed by scripts/install-deps) rendered it: the DOM after the
// charts were drawn, and the console log.
struct RenderedPage {
    std::string dom, console;
    int charts = -1;  // data-charts: set once every chart has rendered
    int svgs = 0;
};

RenderedPage loadInChromium(const fs::path& index, const fs::path& work) {
    fs::path profile = work / "chromium-profile";
    fs::path dom = work / "dom.html", log = work / "console.log";
    std::string command = "chromium --headless=new --no-sandbox --disable-gpu --disable-quic --no-first-run "
                          "--disable-background-networking --disable-component-update --disable-sync "
                          "--user-data-dir='" + profile.string() + "' --enable-logging=stderr --v=0 "
                          "--virtual-time-budget=20000 --dump-dom 'file://" + index.string() +
                          "' > '" + dom.string() + "' 2> '" + log.string() + "'";
    int status = std::system(command.c_str());
    RenderedPage page;
    page.console = readAll(log);
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        ADD_FAILURE() << "chromium failed:\n" << page.console;
        return page;
    }
    page.dom = readAll(dom);
    std::smatch m;
    if (std::regex_search(page.dom, m, std::regex("data-charts=\"(\\d+)\""))) page.charts = std::stoi(m[1]);
    for (auto pos = page.dom.find("<svg"); pos != std::string::npos; pos = page.dom.find("<svg", pos + 1)) ++page.svgs;
    return page;
}

void expectCleanConsole(const RenderedPage& page) {
    for (const char* bad : {"Uncaught", "CONSOLE(", "Failed to load"}) {
        // CONSOLE lines are every console message; the page logs nothing when all is well.
        EXPECT_EQ(page.console.find(bad), std::string::npos) << "console:\n" << page.console;
    }
}

// Loads the page in a real headless Chromium: every chart renders as SVG and the console shows no
// error.
TEST_F(HtmlReport, LoadsInHeadlessChromiumWithEveryChartAndNoConsoleError) {
    fs::path out = dir_ / "report";
    writeHtmlReport(input(), out);
    RenderedPage page = loadInChromium(out / "index.html", dir_);
    ASSERT_GE(page.charts, 0) << "charts never finished rendering";
    EXPECT_GE(page.charts, 2) << "the lobe plot and the sample report's albedo curve";
    EXPECT_GE(page.svgs, page.charts);
    EXPECT_NE(page.dom.find("summary-grid"), std::string::npos);
    EXPECT_EQ(page.dom.find("Speed and accuracy"), std::string::npos) << "no trade document, no trade section";
    expectCleanConsole(page);
}

// A trade document of two axes (one with a zero error, which a log axis cannot show), as
// bench/shadecheck_trade writes it: one scatter per axis with its Pareto front.
constexpr const char* kTradeDocument = R"({"schema": "shadecheck-trade", "schemaVersion": 1, "tool": "shadecheck_trade",
  "size": "quick", "createdAt": "2024-01-01T00:00:00Z", "wallSeconds": 1.5, "denormals": "IEEE", "threads": 2,
  "build": {"compiler": "GCC", "flags": "", "commit": "x"}, "machine": {"cpu": "test cpu", "hardwareThreads": 2},
  "axes": [
   {"name": "fresnel-gold", "description": "exact vs Schlick", "reference": "long double", "errorMetric": "max rel",
    "timeUnit": "ns per evaluation", "front": ["exact conductor", "schlick"],
    "variants": [{"name": "exact conductor", "error": 7e-7, "errorUlps": 8.4, "timeNs": 30.0, "timeSpread": 0.1,
                  "onFront": true, "dominatedBy": null, "worstCase": "", "check": ""},
                 {"name": "schlick", "error": 0.005, "timeNs": 15.0, "timeSpread": 0.1, "onFront": true,
                  "dominatedBy": null, "worstCase": "", "check": ""}]},
   {"name": "precision", "description": "float vs double vs long double", "reference": "long double",
    "errorMetric": "max rel", "timeUnit": "ns per evaluation", "front": ["double", "long double"],
    "variants": [{"name": "float", "error": 7e-7, "timeNs": 40.0, "timeSpread": 0.1, "onFront": false,
                  "dominatedBy": "double", "worstCase": "", "check": ""},
                 {"name": "double", "error": 1e-15, "timeNs": 35.0, "timeSpread": 0.1, "onFront": true,
                  "dominatedBy": null, "worstCase": "", "check": ""},
                 {"name": "long double", "error": 0, "timeNs": 280.0, "timeSpread": 0.1, "onFront": true,
                  "dominatedBy": null, "worstCase": "", "check": ""}]}]})";

TEST_F(HtmlReport, DrawsTheSpeedAccuracyPlotOfATradeDocumentInChromium) {
    fs::path out = dir_ / "report";
    HtmlReportInput in = input();
    in.tradeJson = checkTradeDocument(kTradeDocument, "test trade document");
    writeHtmlReport(in, out);
    EXPECT_NE(readAll(out / "data.js").find("window.SHADECHECK_TRADE = {"), std::string::npos);
    RenderedPage page = loadInChromium(out / "index.html", dir_);
    ASSERT_GE(page.charts, 0) << "charts never finished rendering";
    EXPECT_GE(page.charts, 2 + 2) << "the model charts and one trade chart per axis";
    EXPECT_GE(page.svgs, page.charts);
    EXPECT_NE(page.dom.find("Speed and accuracy"), std::string::npos);
    // Vega renders each chart's title as SVG text: both axes' scatters are there.
    for (const char* axis : {">fresnel-gold<", ">precision<"}) EXPECT_NE(page.dom.find(axis), std::string::npos) << axis;
    expectCleanConsole(page);
}

TEST(TradeDocument, RejectsAnotherSchemaAndAVariantWithoutATimeNamingThePath) {
    try {
        checkTradeDocument(R"({"schema": "shadecheck-report", "schemaVersion": 1})", "t.json");
        ADD_FAILURE() << "accepted another schema";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("t.json: /schema"), std::string::npos) << e.what();
    }
    std::string noTime = R"({"schema": "shadecheck-trade", "schemaVersion": 1, "axes": [{"name": "pow",
        "variants": [{"name": "std::pow", "error": 1e-6, "onFront": true}]}]})";
    try {
        checkTradeDocument(noTime, "t.json");
        ADD_FAILURE() << "accepted a variant without a time";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("t.json: /axes/0/variants/0: missing required key 'timeNs'"), std::string::npos) << e.what();
    }
}

TEST(TradeDocument, ReadsTheTradeInsideABenchDocument) {
    // What `shadecheck bench --trade --json` writes: the trade under /trade of a bench document.
    const std::string bench = std::string(R"({"schema": "shadecheck-bench", "schemaVersion": 1, "suites": [], "trade": )") +
                              kTradeDocument + "}";
    EXPECT_EQ(checkTradeDocument(bench, "b.json"), checkTradeDocument(kTradeDocument, "t.json"));
    try {
        checkTradeDocument(R"({"schema": "shadecheck-bench", "schemaVersion": 1, "suites": []})", "b.json");
        ADD_FAILURE() << "accepted a bench document without a trade";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("b.json: /: missing required key 'trade': this bench document holds no trade run"), std::string::npos)
            << e.what();
    }
    try {
        checkTradeDocument(R"({"schema": "shadecheck-bench", "trade": {"schema": "shadecheck-trade", "schemaVersion": 7}})",
                           "b.json");
        ADD_FAILURE() << "accepted a trade of another version";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("b.json: /trade/schemaVersion"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace shadecheck
