// The result record every validator returns: verdict, the figure measured against its threshold,
// the worst case found, the seed and sample count, the command that reproduces the case alone,
// curves for the report, and the statistical re-run. Results are data, never exceptions.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "models/vec.h"

namespace shadecheck {

// Pass and Fail answer a property the model claims; ExpectedFailure and UnexpectedPass answer one
// it does not claim (the lecture's Phong is not reciprocal). Error: the validator could not run.
enum class Verdict { Pass, Fail, ExpectedFailure, UnexpectedPass, Error };

const char* toString(Verdict v);

// A verdict that does not fail the gate: everything but Fail and Error. An unexpected pass is
// reported, but it is not a failure of the model (compare pytest's non-strict xpass).
constexpr bool isAcceptable(Verdict v) { return v != Verdict::Fail && v != Verdict::Error; }

// The verdict for a property, from whether the model claims it and whether it was shown to hold.
constexpr Verdict verdictFor(bool claimed, bool holds) {
    if (claimed) return holds ? Verdict::Pass : Verdict::Fail;
    return holds ? Verdict::UnexpectedPass : Verdict::ExpectedFailure;
}

// A named number measured along the way (worst ratio, worst albedo, ...).
struct Measure {
    std::string name;
    double value = 0.0;
};

// A curve for the report: y (with an optional confidence band) against x.
struct Curve {
    std::string name;    // "albedo", "loss", "chi-square observed", ...
    std::string xLabel;  // "theta_o (deg)"
    std::string yLabel;
    std::vector<double> x, y, lower, upper;  // lower/upper empty when there is no band
};

// The worst case found: the directions, the parameters, and what went wrong there.
struct WorstCase {
    Vec3<double> wi, wo;
    std::string parameters;  // ParameterSet::toString()
    std::string what;
};

// One run of a statistical validator (the first, and the re-run with ten times the samples).
struct RunRecord {
    std::uint64_t seed = 0;
    std::uint64_t samples = 0;
    double figure = 0.0;
    bool holds = false;
    std::string summary;
};

struct ValidationResult {
    std::string validator;
    std::string model;
    std::string preset;
    Verdict verdict = Verdict::Error;
    bool claimed = true;  // does the model claim the property?
    bool holds = false;   // was the property shown to hold?
    // A failure of a statistical test (not of a deterministic check): eligible for the re-run.
    bool statisticalFailure = false;

    std::string figureName;
    double figure = 0.0;
    std::string thresholdText;  // "<= 1e-06", ">= 0.0005 (Sidak-corrected 0.01)", "report only"
    double threshold = 0.0;

    WorstCase worst;
    std::uint64_t seed = 0;
    std::uint64_t samples = 0;
    std::string tier;
    std::string precision = "float64";  // what the model was judged at: float64, float32 or float16
    std::string reproduce;  // shadecheck validate --model M --preset P --validator V --seed S --tier T

    std::vector<Measure> measures;
    std::vector<Curve> curves;
    std::vector<std::string> notes;
    std::vector<RunRecord> runs;  // both runs when a statistical failure was re-run
    std::string message;          // for Error: what went wrong
};

// Sets the verdict from `claimed` and `holds`.
// A threshold's text ("<= 1e-06"), made from the constant it states so the two cannot drift:
// `relation`, then the value as a stream prints it, then `after`.
inline std::string thresholdText(std::string_view relation, double value, std::string_view after = "") {
    std::ostringstream text;
    text << relation << " " << value << after;
    return text.str();
}

inline void decide(ValidationResult& r) { r.verdict = verdictFor(r.claimed, r.holds); }

// Whether a record's verdict is the one its claimed and holds give (an ERROR may carry any): what
// a merge checks, so a FAIL edited into a PASS is caught. One exception, the isotropy validator's:
// a model that claims anisotropy (claims no isotropy) and shows it passes.
inline bool verdictFollowsFromTheRecord(const ValidationResult& r) {
    if (r.verdict == Verdict::Error || r.verdict == verdictFor(r.claimed, r.holds)) return true;
    return r.validator == "isotropy" && !r.claimed && !r.holds && r.verdict == Verdict::Pass;
}

// One line: verdict, validator, model/preset, figure against threshold, worst case.
std::string summaryLine(const ValidationResult& r);

}  // namespace shadecheck
