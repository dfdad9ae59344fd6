#include "report/report.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

namespace shadecheck {

VerdictCounts countVerdicts(const std::vector<ValidationResult>& results) {
    VerdictCounts c;
    for (const auto& r : results) {
        switch (r.verdict) {
            case Verdict::Pass: ++c.pass; break;
            case Verdict::Fail: ++c.fail; break;
            case Verdict::ExpectedFailure: ++c.expectedFailure; break;
            case Verdict::UnexpectedPass: ++c.unexpectedPass; break;
            case Verdict::Error: ++c.error; break;
        }
    }
    return c;
}

std::string caseKey(const ValidationResult& r) { return r.model + "/" + r.preset + "/" + r.validator; }

Enumeration enumerationOf(std::vector<std::string> keys) {
    std::sort(keys.begin(), keys.end());
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis
    for (const std::string& key : keys) {
        for (char c : key + "\n") {
            hash ^= static_cast<unsigned char>(c);
            hash *= 1099511628211ull;  // FNV-1a 64 prime
        }
    }
    char digits[17];
    std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
    return {keys.size(), digits};
}

std::string utcTimestamp() {
    std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return buffer;
}

}  // namespace shadecheck
