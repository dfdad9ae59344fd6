#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shadecheck::render {
namespace {

// One binary16 step (ulp) at |x|: 2^(e − 10) for normal halves.
double halfStep(double x) {
    int exponent = 0;
    std::frexp(std::abs(x), &exponent);  // |x| = m·2^exponent, m ∈ [0.5, 1)
    return std::ldexp(1.0, std::max(exponent - 1, -14) - 10);
}

double channelTolerance(double reference, double tolerance) {
    return std::abs(reference) > 2.0 ? std::max(tolerance, halfStep(reference)) : tolerance;
}

}  // namespace

const char* toString(CompareVerdict v) {
    switch (v) {
        case CompareVerdict::Pass: return "pass";
        case CompareVerdict::Fail: return "fail";
        case CompareVerdict::Error: break;
    }
    return "error";
}

ImageComparison compareImages(const std::string& name, const Image& ours, const Image& reference,
                              const ComparisonThresholds& thresholds, std::size_t worstCount) {
    ImageComparison c;
    c.name = name;
    c.threshold = thresholds.maxShareOver;
    c.tolerance = thresholds.absolute;
    {
        std::ostringstream text;
        text << "<= " << 100.0 * thresholds.maxShareOver << "% of pixels over " << thresholds.absolute
             << " (one half step above 2)";
        c.thresholdText = text.str();
    }
    if (ours.width != reference.width || ours.height != reference.height) {
        c.message = "size differs: ours " + std::to_string(ours.width) + "x" + std::to_string(ours.height) +
                    ", reference " + std::to_string(reference.width) + "x" + std::to_string(reference.height);
        return c;
    }
    double sum = 0.0, sumSquares = 0.0;
    std::vector<PixelDifference> all;
    for (int y = 0; y < ours.height; ++y) {
        for (int x = 0; x < ours.width; ++x) {
            PixelDifference d{x, y, {}, {}, 0.0};
            bool over = false;
            for (int k = 0; k < 3; ++k) {
                const float value = ours.at(x, y)[k];
                d.ours[k] = reference.storage == PixelStorage::Srgb8 ? roundToSrgb8(value) : roundToHalf(value);
                d.reference[k] = reference.at(x, y)[k];
                const double e = std::abs(double(d.ours[k]) - double(d.reference[k]));
                sum += e;
                sumSquares += e * e;
                d.error = std::max(d.error, e);
                over = over || !(e <= channelTolerance(d.reference[k], thresholds.absolute));
            }
            c.pixelsOver += over ? 1 : 0;
            all.push_back(d);
        }
    }
    c.pixelCount = all.size();
    const double n = 3.0 * double(c.pixelCount);
    c.meanError = sum / n;
    c.rmsError = std::sqrt(sumSquares / n);
    const auto worstEnd = all.begin() + std::ptrdiff_t(std::min(worstCount, all.size()));
    std::partial_sort(all.begin(), worstEnd, all.end(),
                      [](const PixelDifference& a, const PixelDifference& b) { return a.error > b.error; });
    c.worst.assign(all.begin(), worstEnd);
    c.maxError = c.worst.empty() ? 0.0 : c.worst.front().error;
    // PSNR with peak 1 (display white); infinite for identical images.
    c.psnr = c.rmsError > 0.0 ? 20.0 * std::log10(1.0 / c.rmsError) : INFINITY;
    c.figure = double(c.pixelsOver) / double(c.pixelCount);
    c.verdict = c.figure <= c.threshold ? CompareVerdict::Pass : CompareVerdict::Fail;
    return c;
}

Image differenceImage(const Image& ours, const Image& reference, double tolerance) {
    Image out(ours.width, ours.height);
    for (int y = 0; y < ours.height && y < reference.height; ++y) {
        for (int x = 0; x < ours.width && x < reference.width; ++x) {
            double e = 0.0, limit = tolerance;
            for (int k = 0; k < 3; ++k) {
                e = std::max(e, std::abs(double(roundToHalf(ours.at(x, y)[k])) - reference.at(x, y)[k]));
                limit = std::max(limit, channelTolerance(reference.at(x, y)[k], tolerance));
            }
            float* p = out.at(x, y);
            const double s = e / limit;
            if (e == 0.0) {
                p[0] = p[1] = p[2] = 0.0f;
            } else if (s <= 1.0) {  // blue → green within tolerance
                p[0] = 0.0f;
                p[1] = float(0.2 + 0.8 * s);
                p[2] = float(1.0 - s);
            } else {  // yellow → red above it
                p[0] = 1.0f;
                p[1] = float(std::max(0.0, 1.0 - std::log10(s)));
                p[2] = 0.0f;
            }
        }
    }
    return out;
}

std::string formatComparison(const ImageComparison& c) {
    std::ostringstream s;
    s << c.name << ": " << toString(c.verdict);
    if (!c.message.empty()) s << " (" << c.message << ")";
    s << "\n  max " << c.maxError << ", mean " << c.meanError << ", rms " << c.rmsError << ", psnr " << c.psnr
      << " dB\n  pixels over " << c.tolerance << ": " << c.pixelsOver << " of " << c.pixelCount << " ("
      << 100.0 * c.figure << "%, allowed " << 100.0 * c.threshold << "%)\n";
    if (!c.reproduce.empty()) s << "  reproduce: " << c.reproduce << "\n";
    for (const auto& d : c.worst) {
        if (d.error == 0.0) break;
        s << "  (" << d.x << ", " << d.y << ") error " << d.error << ": ours " << d.ours[0] << " " << d.ours[1] << " "
          << d.ours[2] << ", reference " << d.reference[0] << " " << d.reference[1] << " " << d.reference[2] << "\n";
    }
    return s.str();
}

}  // namespace shadecheck::render
