#include "validators/result.h"

#include <sstream>

#include "validators/config.h"

namespace shadecheck {

const char* toString(Verdict v) {
    switch (v) {
        case Verdict::Pass: return "PASS";
        case Verdict::Fail: return "FAIL";
        case Verdict::ExpectedFailure: return "XFAIL";
        case Verdict::UnexpectedPass: return "XPASS";
        case Verdict::Error: return "ERROR";
    }
    return "?";
}

const char* toString(Tier t) { return t == Tier::Quick ? "quick" : "full"; }

bool parseTier(std::string_view text, Tier& tier) {
    if (text == "quick") tier = Tier::Quick;
    else if (text == "full") tier = Tier::Full;
    else return false;
    return true;
}

std::string summaryLine(const ValidationResult& r) {
    std::ostringstream s;
    s << toString(r.verdict) << "  " << r.validator << "  " << r.model << "/" << r.preset << "  ";
    if (r.precision != "float64") s << "[" << r.precision << "]  ";
    if (r.verdict == Verdict::Error) {
        s << "error: " << r.message;
        return s.str();
    }
    s << r.figureName << " = " << r.figure << " (" << r.thresholdText << ")";
    s << "  worst: wi=" << r.worst.wi << " wo=" << r.worst.wo;
    if (!r.worst.what.empty()) s << " [" << r.worst.what << "]";
    if (r.runs.size() == 2) s << "  (re-run: first " << r.runs[0].summary << ")";
    return s.str();
}

}  // namespace shadecheck
