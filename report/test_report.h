// A small report with one result of each verdict, shared by the report writers' tests.
#pragma once

#include <cmath>

#include "report/report.h"

namespace shadecheck::testing {

inline Report sampleReport() {
    Report report;
    report.meta.tier = "quick";
    report.meta.seed = 7;
    report.meta.createdAt = "2026-12-13T00:00:00Z";
    report.meta.build = {"0.1.0", "GCC 12.2.0", "-O3", "Release", "abc123"};
    report.meta.machine = {"Test CPU", 2, "Linux", "avx2", "avx512"};
    auto make = [](std::string model, std::string validator, Verdict v) {
        ValidationResult r;
        r.model = std::move(model);
        r.preset = "typical";
        r.validator = std::move(validator);
        r.verdict = v;
        r.claimed = v == Verdict::Pass || v == Verdict::Fail;
        r.holds = v == Verdict::Pass || v == Verdict::UnexpectedPass;
        r.figureName = "max relative error";
        r.figure = 0.25;
        r.threshold = 1e-6;
        r.thresholdText = "<= 1e-06";
        r.worst = {{0, 0, 1}, {0.6, 0, 0.8}, "ke=32", "f(wi,wo) & f(wo,wi) differ <by> \"25%\""};
        r.seed = 42;
        r.samples = 1000;
        r.tier = "quick";
        r.reproduce = "shadecheck validate --model " + r.model + " --preset typical --validator " + r.validator;
        return r;
    };
    report.results.push_back(make("lambert", "reciprocity", Verdict::Pass));
    report.results.push_back(make("phong-lecture", "reciprocity", Verdict::ExpectedFailure));
    report.results.push_back(make("broken<&>", "energy", Verdict::Fail));
    report.results.push_back(make("phong", "energy", Verdict::UnexpectedPass));
    ValidationResult error = make("plugin", "sampling", Verdict::Error);
    error.message = "plugin crashed: SIGSEGV";
    error.figure = std::nan("");
    error.curves.push_back({"albedo", "theta_o (deg)", "albedo", {0, 45, 89.9}, {1, 0.9, HUGE_VAL}, {0.9, 0.8, 0.7}, {1.1, 1, 0.9}});
    error.measures.push_back({"worst albedo", 1.5});
    error.notes.push_back("re-run with 10x samples");
    error.runs.push_back({1, 1000, 0.5, false, "first run"});
    report.results.push_back(error);
    return report;
}

}  // namespace shadecheck::testing
