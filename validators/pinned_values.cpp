#include "validators/pinned_values.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "validators/directions.h"
#include "validators/relative_error.h"

namespace shadecheck {

namespace {

// `count` elements of `from` at evenly spread positions (the middle of each of `count` equal runs).
void takeEvenlySpread(const std::vector<DirectionPair>& from, std::size_t count, std::vector<DirectionPair>& into) {
    count = std::min(count, from.size());
    for (std::size_t k = 0; k < count; ++k) into.push_back(from[(2 * k + 1) * from.size() / (2 * count)]);
}

}  // namespace

std::vector<DirectionPair> pinnedPairs(Tier tier, std::uint64_t seed, std::size_t count) {
    const std::vector<DirectionPair> all = differentialPairs(tier, seed, DeclaredPrecision::Float32);
    if (count >= all.size()) return all;
    std::vector<DirectionPair> grazing, other;
    for (const auto& p : all) (std::min(p.first.z, p.second.z) <= kGrazingPinCosine ? grazing : other).push_back(p);
    // Half grazing (rounded up), the rest from the others; a short half lends to the other.
    std::size_t fromGrazing = std::min(grazing.size(), std::max((count + 1) / 2, count - std::min(count, other.size())));
    std::vector<DirectionPair> out;
    takeEvenlySpread(grazing, fromGrazing, out);
    takeEvenlySpread(other, count - fromGrazing, out);
    return out;
}

std::vector<PinnedValue> pinValues(const ModelEntry& model, const std::vector<const Preset*>& presets, Tier tier,
                                   std::uint64_t seed, std::size_t count) {
    std::vector<PinnedValue> out;
    const auto pairs = pinnedPairs(tier, seed, count);
    for (const Preset* preset : presets) {
        ModelHandle handle = model.create(preset->values);
        for (const auto& [wi, wo] : pairs)
            out.push_back({model.info.name, preset->values, wi, wo, handle.eval(wi, wo), ""});
    }
    return out;
}

ValidationResult compareWithPinnedValues(const ModelEntry& candidate, const std::vector<PinnedValue>& values,
                                         const DifferentialConfig& config) {
    ValidationResult r;
    r.validator = "differential";
    r.model = candidate.info.name;
    r.preset = "pinned-values";
    r.claimed = true;
    r.seed = config.seed;
    r.tier = toString(config.tier);
    r.figureName = "max relative error";
    r.precision = toString(candidate.precision);
    const double tolerance = toleranceFor(config, candidate.precision);
    const double roundingFactor = config.referenceRoundingFactor * referenceRoundingScale(candidate.precision);
    r.threshold = tolerance;
    {
        std::ostringstream t;
        t << "<= " << tolerance << " x max(1, condition) per value (" << toString(candidate.precision) << ")";
        r.thresholdText = t.str();
    }

    // The records of this model, grouped by parameter setting (each setting is one handle).
    std::vector<std::pair<ParameterSet, std::vector<const PinnedValue*>>> groups;
    std::set<std::string> named;
    for (const auto& v : values) {
        named.insert(v.model);
        if (v.model != candidate.info.name) continue;
        ParameterSet full = ParameterSet::defaults(candidate.schema);
        for (const auto& e : v.parameters.entries()) {
            if (e.kind == ParameterKind::Color) full.set(e.name, e.value);
            else full.set(e.name, e.value.r);
        }
        try {
            validateParameters(candidate.schema, full);
        } catch (const ParameterError& e) {
            throw ParameterError(v.where + ": " + e.what());
        }
        auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == full; });
        if (group == groups.end()) groups.push_back({full, {&v}});
        else group->second.push_back(&v);
    }
    if (groups.empty()) {
        std::string list;
        for (const auto& n : named) list += (list.empty() ? "" : ", ") + n;
        throw ParameterError("no reference value names the model '" + candidate.info.name + "' (the records name: " +
                             (list.empty() ? "none" : list) + ")");
    }

    double maxRelative = 0.0, worstRatio = -1.0, sumSquares = 0.0;
    std::uint64_t count = 0;
    const PinnedValue* maxAt = nullptr;
    try {
        for (const auto& [parameters, records] : groups) {
            ModelHandle handle = candidate.create(parameters);
            std::vector<Rgb<double>> got(records.size());
            double peak = 0.0;
            for (std::size_t k = 0; k < records.size(); ++k) {
                got[k] = handle.eval(records[k]->wi, records[k]->wo);
                for (int c = 0; c < 3; ++c) {
                    if (std::isfinite(got[k][c])) peak = std::max(peak, std::abs(got[k][c]));
                    if (std::isfinite(records[k]->value[c])) peak = std::max(peak, std::abs(records[k]->value[c]));
                }
            }
            const double floor = nearZeroFloor(peak);
            for (std::size_t k = 0; k < records.size(); ++k) {
                const PinnedValue& pin = *records[k];
                Rgb<double> condition = evalCondition(handle, pin.wi, pin.wo, got[k], floor);
                Rgb<double> rounding(0.0);
                if (handle.hasPrecision(Precision::Float)) {
                    Rgb<double> single = rgbCast<double>(
                        handle.evalAt(Precision::Float, vecCast<long double>(pin.wi), vecCast<long double>(pin.wo)));
                    for (int c = 0; c < 3; ++c) rounding[c] = std::isfinite(single[c] - got[k][c]) ? std::abs(single[c] - got[k][c]) : 0.0;
                }
                for (int c = 0; c < 3; ++c) {
                    double relative = relativeError(got[k][c], pin.value[c], floor);
                    double allowed = tolerance * std::max(1.0, condition[c]) * std::max(std::abs(pin.value[c]), floor) +
                                     roundingFactor * rounding[c];
                    double error = std::abs(got[k][c] - pin.value[c]);
                    double ratio = !std::isfinite(error) ? std::numeric_limits<double>::infinity()
                                   : error == 0.0       ? 0.0
                                                        : error / allowed;
                    sumSquares += relative * relative;
                    ++count;
                    maxRelative = std::max(maxRelative, relative);
                    if (ratio > worstRatio) {
                        worstRatio = ratio;
                        maxAt = &pin;
                        std::ostringstream s;
                        s.precision(9);
                        s << "eval channel " << "rgb"[c] << ": candidate " << got[k][c] << ", pinned " << pin.value[c]
                          << ", relative error " << relative << ", allowed "
                          << allowed / std::max(std::abs(pin.value[c]), floor) << " (" << pin.where << ")";
                        r.worst = {pin.wi, pin.wo, parameters.toString(), s.str()};
                    }
                }
            }
        }
    } catch (const std::exception& e) {
        r.verdict = Verdict::Error;
        r.message = std::string("evaluating the candidate failed: ") + e.what();
        return r;
    }
    r.figure = maxRelative;
    r.holds = worstRatio <= 1.0;
    r.measures.push_back({"eval max relative error", maxRelative});
    r.measures.push_back({"eval RMS relative error", count ? std::sqrt(sumSquares / static_cast<double>(count)) : 0.0});
    r.measures.push_back({"eval worst error / allowed", worstRatio});
    r.measures.push_back({"pinned values", static_cast<double>(count / 3)});
    r.measures.push_back({"parameter settings", static_cast<double>(groups.size())});
    r.notes.push_back("reference: " + std::to_string(count / 3) + " pinned values" +
                      (maxAt && !maxAt->where.empty() ? " (worst at " + maxAt->where + ")" : ""));
    decide(r);
    return r;
}

}  // namespace shadecheck
