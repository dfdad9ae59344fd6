#include "runner/list.h"

#include <cstdio>
#include <ostream>

#include "models/registry.h"
#include "models/rng.h"

namespace shadecheck::runner {
namespace {

std::string claimsText(const Claims& c) {
    std::string s;
    auto add = [&](bool on, const char* name) { s += std::string(on ? "+" : "-") + name + " "; };
    add(c.reciprocal, "reciprocal");
    add(c.energyConserving, "energy-conserving");
    add(c.isotropic, "isotropic");
    if (c.hasDeltaLobe) s += "+delta";
    return s;
}

// Monte Carlo albedo ρ(wo) = E[f·cosθi/pdf] with the model's own sampler; reported with its
// standard error so nobody mistakes it for a verdict.
std::pair<double, double> sampledAlbedo(const ModelHandle& model, const Vec3<double>& wo, int n) {
    double sum = 0.0, sumSquares = 0.0;
    for (int i = 0; i < n; ++i) {
        CounterRng rng(hashString(model.info().name), static_cast<std::uint64_t>(i));
        Vec2<double> u = rng.uniform2<double>();
        auto s = model.sample(wo, u, rng.uniform<double>());
        double w = s ? s->weight.g : 0.0;
        sum += w;
        sumSquares += w * w;
    }
    double mean = sum / n;
    double variance = std::max(0.0, sumSquares / n - mean * mean);
    return {mean, std::sqrt(variance / n)};
}

std::string format(const char* fmt, double a, double b) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, fmt, a, b);
    return buffer;
}

}  // namespace

int runList(const ListOptions& options, std::ostream& out) {
    int shown = 0;
    for (const auto& entry : builtinModels()) {
        if (!options.model.empty() && entry.info.name != options.model) continue;
        ++shown;
        out << entry.info.name << "  —  " << entry.info.summary << "\n";
        out << "  formula:  " << entry.info.formula << "\n";
        out << "  citation: " << entry.info.citation << "\n";
        out << "  claims:   " << claimsText(entry.info.claims) << "\n";
        for (const auto& spec : entry.schema)
            out << "  param " << spec.name << (spec.kind == ParameterKind::Color ? " (rgb)" : "") << " in ["
                << spec.min << ", " << spec.max << "]: " << spec.description << "\n";
        if (!options.evaluate) continue;
        const Vec3<double> normal{0, 0, 1};
        const Vec3<double> wo60 = sphericalDirection(60.0 * kPi<double> / 180.0, 0.0);
        const Vec3<double> wi45 = sphericalDirection(45.0 * kPi<double> / 180.0, kPi<double>);
        const Vec3<double> wo45 = sphericalDirection(45.0 * kPi<double> / 180.0, 0.0);
        for (const auto& preset : entry.presets) {
            ModelHandle model = entry.create(preset.values);
            Rgb<double> fMirror45 = model.eval(wi45, wo45);
            auto [a0, e0] = sampledAlbedo(model, normal, 20000);
            auto [a60, e60] = sampledAlbedo(model, wo60, 20000);
            out << "  preset " << preset.name << (preset.lossless ? " [lossless]" : "") << ": "
                << preset.values.toString() << "\n"
                << "      f(45° mirror pair) = " << fMirror45.g << " /sr;  albedo(0°) ≈ "
                << format("%.4f ± %.4f", a0, e0) << ";  albedo(60°) ≈ " << format("%.4f ± %.4f", a60, e60)
                << "\n";
        }
    }
    if (shown == 0) {
        out << "no built-in model is named '" << options.model << "'\n";
        return 2;
    }
    return 0;
}

}  // namespace shadecheck::runner
