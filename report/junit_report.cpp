#include "report/junit_report.h"

#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace shadecheck {

std::string escapeXml(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (unsigned char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                // XML 1.0 allows tab, newline and carriage return among the control characters.
                if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += static_cast<char>(c);
        }
    }
    return out;
}

namespace {

std::string details(const ValidationResult& r) {
    std::ostringstream out;
    out << summaryLine(r) << "\n";
    out << "judged at " << r.precision << ", threshold " << r.thresholdText << "\n";
    if (!r.worst.what.empty())
        out << "worst case: " << r.worst.what << " at wi=" << r.worst.wi << " wo=" << r.worst.wo << " with "
            << r.worst.parameters << "\n";
    for (const auto& run : r.runs) out << "run: seed " << run.seed << ", " << run.samples << " samples: " << run.summary << "\n";
    for (const auto& note : r.notes) out << "note: " << note << "\n";
    if (!r.message.empty()) out << r.message << "\n";
    out << "reproduce: " << r.reproduce << "\n";
    return out.str();
}

}  // namespace

std::string toJUnitXml(const Report& report) {
    std::map<std::string, std::vector<const ValidationResult*>> byModel;
    for (const auto& r : report.results) byModel[r.model].push_back(&r);
    VerdictCounts all = countVerdicts(report.results);

    std::ostringstream xml;
    xml << std::fixed << std::setprecision(3);  // xs:decimal allows no exponent
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xml << "<testsuites name=\"shadecheck\" tests=\"" << all.total() << "\" failures=\"" << all.fail << "\" errors=\""
        << all.error << "\" time=\"" << report.meta.wallSeconds << "\">\n";
    int id = 0;
    for (const auto& [model, results] : byModel) {
        int failures = 0, errors = 0;
        std::set<std::string> precisions;  // one per run of a model, but a merged report may hold more
        for (const auto* r : results) {
            failures += r->verdict == Verdict::Fail;
            errors += r->verdict == Verdict::Error;
            precisions.insert(r->precision);
        }
        std::string precision;
        for (const auto& p : precisions) precision += (precision.empty() ? "" : ",") + p;
        xml << "  <testsuite name=\"" << escapeXml(model) << "\" id=\"" << id++ << "\" tests=\"" << results.size()
            << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"0\" timestamp=\""
            << escapeXml(report.meta.createdAt) << "\" hostname=\"localhost\" time=\"0\">\n";
        xml << "    <properties>\n"
            << "      <property name=\"tier\" value=\"" << escapeXml(report.meta.tier) << "\"/>\n"
            << "      <property name=\"seed\" value=\"" << report.meta.seed << "\"/>\n"
            << "      <property name=\"precision\" value=\"" << escapeXml(precision) << "\"/>\n"
            << "      <property name=\"commit\" value=\"" << escapeXml(report.meta.build.commit) << "\"/>\n"
            << "    </properties>\n";
        for (const auto* r : results) {
            xml << "    <testcase classname=\"shadecheck." << escapeXml(model) << "\" name=\""
                << escapeXml(r->preset + "/" + r->validator) << "\" time=\"0\">\n";
            if (r->verdict == Verdict::Fail) {
                xml << "      <failure message=\"" << escapeXml(summaryLine(*r)) << "\" type=\"fail\">"
                    << escapeXml(details(*r)) << "</failure>\n";
            } else if (r->verdict == Verdict::Error) {
                xml << "      <error message=\"" << escapeXml(r->message) << "\" type=\"error\">" << escapeXml(details(*r))
                    << "</error>\n";
            } else {
                xml << "      <system-out>" << escapeXml(details(*r)) << "</system-out>\n";
            }
            xml << "    </testcase>\n";
        }
        xml << "    <system-out></system-out>\n    <system-err></system-err>\n";
        xml << "  </testsuite>\n";
    }
    xml << "</testsuites>\n";
    return xml.str();
}

}  // namespace shadecheck
