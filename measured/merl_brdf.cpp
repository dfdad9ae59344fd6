#include "measured/merl_brdf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "measured/lookup_model.h"
#include "models/scalar.h"

namespace shadecheck {
namespace {

constexpr double kHalfPi = 0.5 * kPi<double>;

// MERLBRDFRead.cpp's normalize and rotate_vector (Rodrigues' formula), operation for operation.
Vec3<double> readerNormalize(const Vec3<double>& v) {
    double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return {v.x / length, v.y / length, v.z / length};
}

Vec3<double> rotateVector(const Vec3<double>& v, const Vec3<double>& axis, double angle) {
    double c = std::cos(angle), s = std::sin(angle);
    double along = (axis.x * v.x + axis.y * v.y + axis.z * v.z) * (1.0 - c);
    Vec3<double> cr{axis.y * v.z - axis.z * v.y, axis.z * v.x - axis.x * v.z, axis.x * v.y - axis.y * v.x};
    return {v.x * c + axis.x * along + cr.x * s, v.y * c + axis.y * along + cr.y * s,
            v.z * c + axis.z * along + cr.z * s};
}

const Vec3<double> kNormal{0.0, 0.0, 1.0};
const Vec3<double> kBinormal{0.0, 1.0, 0.0};

double clampedAcos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

int clampIndex(double x, int n) { return std::clamp(static_cast<int>(x), 0, n - 1); }

}  // namespace

HalfDiffAngles halfDiffAngles(const Vec3<double>& wi, const Vec3<double>& wo) {
    Vec3<double> in = readerNormalize(wi), out = readerNormalize(wo);
    Vec3<double> half = readerNormalize({(in.x + out.x) / 2.0, (in.y + out.y) / 2.0, (in.z + out.z) / 2.0});
    HalfDiffAngles a;
    a.thetaH = clampedAcos(half.z);
    a.phiH = std::atan2(half.y, half.x);
    Vec3<double> diff = rotateVector(rotateVector(in, kNormal, -a.phiH), kBinormal, -a.thetaH);
    a.thetaD = clampedAcos(diff.z);
    a.phiD = std::atan2(diff.y, diff.x);
    return a;
}

DirectionPair directionsFromHalfDiff(double thetaH, double phiH, double thetaD, double phiD) {
    Vec3<double> d = sphericalDirection(thetaD, phiD);
    Vec3<double> wi = rotateVector(rotateVector(d, kBinormal, thetaH), kNormal, phiH);
    Vec3<double> h = sphericalDirection(thetaH, phiH);
    return {wi, reflect(wi, h)};
}

MerlBin merlBin(const HalfDiffAngles& a, const MerlDims& dims) {
    MerlBin bin;
    if (a.thetaH > 0.0) {
        double scaled = (a.thetaH / (kPi<double> / 2.0)) * dims.thetaH;
        bin.thetaH = clampIndex(std::sqrt(scaled * dims.thetaH), dims.thetaH);
    }
    bin.thetaD = clampIndex(a.thetaD / (kPi<double> * 0.5) * dims.thetaD, dims.thetaD);
    double phiD = a.phiD < 0.0 ? a.phiD + kPi<double> : a.phiD;
    bin.phiD = clampIndex(phiD / kPi<double> * dims.phiD, dims.phiD);
    bin.flat = static_cast<std::size_t>(bin.phiD) +
               static_cast<std::size_t>(dims.phiD) *
                   (static_cast<std::size_t>(bin.thetaD) + static_cast<std::size_t>(dims.thetaD) * bin.thetaH);
    return bin;
}

MerlBrdf::MerlBrdf(MerlDims dims, std::vector<double> stored) : dims_(dims), stored_(std::move(stored)) {
    const int values[3] = {dims.thetaH, dims.thetaD, dims.phiD};
    const char* names[3] = {"theta_h", "theta_d", "phi_d"};
    for (int k = 0; k < 3; ++k) {
        if (values[k] <= 0) {
            throw std::invalid_argument(std::string("MERL table: dimension ") + names[k] + " = " +
                                        std::to_string(values[k]) + ", expected > 0");
        }
    }
    if (stored_.size() != 3 * dims.bins()) {
        throw std::invalid_argument("MERL table: " + std::to_string(stored_.size()) + " values, expected 3 x " +
                                    std::to_string(dims.bins()));
    }
}

MerlBrdf MerlBrdf::synthesize(const ModelHandle& model, MerlDims dims) {
    std::size_t n = dims.bins();
    std::vector<double> stored(3 * n, -1.0);
    for (int i = 0; i < dims.thetaH; ++i) {
        double u = (i + 0.5) / dims.thetaH;
        double thetaH = kHalfPi * u * u;
        for (int j = 0; j < dims.thetaD; ++j) {
            double thetaD = (j + 0.5) * kHalfPi / dims.thetaD;
            for (int k = 0; k < dims.phiD; ++k) {
                double phiD = (k + 0.5) * kPi<double> / dims.phiD;
                DirectionPair p = directionsFromHalfDiff(thetaH, 0.0, thetaD, phiD);
                if (!(p.wi.z > 0.0) || !(p.wo.z > 0.0)) continue;
                Rgb<double> f = model.eval(p.wi, p.wo);
                std::size_t flat = static_cast<std::size_t>(k) +
                                   static_cast<std::size_t>(dims.phiD) *
                                       (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims.thetaD) * i);
                for (int c = 0; c < 3; ++c) stored[c * n + flat] = f[c] / kMerlScale[c];
            }
        }
    }
    return MerlBrdf(dims, std::move(stored));
}

std::size_t MerlBrdf::flatIndex(int thetaH, int thetaD, int phiD) const {
    return static_cast<std::size_t>(phiD) +
           static_cast<std::size_t>(dims_.phiD) *
               (static_cast<std::size_t>(thetaD) + static_cast<std::size_t>(dims_.thetaD) * thetaH);
}

bool MerlBrdf::isValid(std::size_t flat) const {
    std::size_t n = dims_.bins();
    return stored_[flat] >= 0.0 && stored_[n + flat] >= 0.0 && stored_[2 * n + flat] >= 0.0;
}

std::size_t MerlBrdf::validCount() const {
    std::size_t count = 0;
    for (std::size_t k = 0; k < dims_.bins(); ++k) count += isValid(k) ? 1 : 0;
    return count;
}

Rgb<double> MerlBrdf::binValue(std::size_t flat) const {
    if (!isValid(flat)) return Rgb<double>(0.0);
    std::size_t n = dims_.bins();
    return {stored_[flat] * kMerlScale[0], stored_[n + flat] * kMerlScale[1], stored_[2 * n + flat] * kMerlScale[2]};
}

Rgb<double> MerlBrdf::lookup(const Vec3<double>& wi, const Vec3<double>& wo, Interpolation interpolation) const {
    if (!(wi.z > 0.0) || !(wo.z > 0.0)) return Rgb<double>(0.0);
    return interpolation == Interpolation::Nearest ? lookupNearest(wi, wo) : lookupMultilinear(wi, wo);
}

Rgb<double> MerlBrdf::lookupNearest(const Vec3<double>& wi, const Vec3<double>& wo) const {
    return binValue(merlBin(halfDiffAngles(wi, wo), dims_).flat);
}

namespace {

using Partial = MerlBrdf::Partial;

Partial mix(const Partial& a, double wa, const Partial& b, double wb) {
    Partial p;
    if (wa > 0.0) {
        p.sum += a.sum * wa;
        p.weightSum += a.weightSum * wa;
    }
    if (wb > 0.0) {
        p.sum += b.sum * wb;
        p.weightSum += b.weightSum * wb;
    }
    return p;
}

}  // namespace

MerlBrdf::Partial MerlBrdf::phiValue(int i, int j, double phiDCoord) const {
    // Periodic in φd with period π (the reciprocity fold): bin centres k + ½ wrap from the last
    // bin to the first.
    double xp = phiDCoord - std::floor(phiDCoord / dims_.phiD) * dims_.phiD;
    int k0 = std::min(static_cast<int>(xp), dims_.phiD - 1);
    int k1 = (k0 + 1) % dims_.phiD;
    double tp = xp - k0;
    Partial p;
    for (auto [k, w] : {std::pair{k0, 1.0 - tp}, std::pair{k1, tp}}) {
        std::size_t flat = flatIndex(i, j, k);
        if (w == 0.0 || !isValid(flat)) continue;
        p.sum += binValue(flat) * w;
        p.weightSum += w;
    }
    return p;
}

MerlBrdf::Partial MerlBrdf::phiAverage(int i, int j) const {
    Partial p;
    double w = 1.0 / dims_.phiD;
    for (int k = 0; k < dims_.phiD; ++k) {
        std::size_t flat = flatIndex(i, j, k);
        if (!isValid(flat)) continue;
        p.sum += binValue(flat) * w;
        p.weightSum += w;
    }
    return p;
}

MerlBrdf::Partial MerlBrdf::rowValue(int i, double thetaDIndex, double phiDCoord) const {
    if (thetaDIndex < 0.5) {
        // θd = 0 (wi = wo) is the second degeneracy: d is the normal and φd is noise. Blend toward
        // the φd-average of the first θd bin, as for θh = 0.
        double t = thetaDIndex / 0.5;
        return mix(phiAverage(i, 0), 1.0 - t, phiValue(i, 0, phiDCoord), t);
    }
    double xd = std::min(thetaDIndex - 0.5, dims_.thetaD - 1.0);
    int j0 = static_cast<int>(xd);
    int j1 = std::min(j0 + 1, dims_.thetaD - 1);
    double td = xd - j0;
    return mix(phiValue(i, j0, phiDCoord), 1.0 - td, phiValue(i, j1, phiDCoord), td);
}

MerlBrdf::Partial MerlBrdf::rowAverage(double thetaDIndex) const {
    if (thetaDIndex < 0.5) return phiAverage(0, 0);
    double xd = std::min(thetaDIndex - 0.5, dims_.thetaD - 1.0);
    int j0 = static_cast<int>(xd);
    int j1 = std::min(j0 + 1, dims_.thetaD - 1);
    double td = xd - j0;
    return mix(phiAverage(0, j0), 1.0 - td, phiAverage(0, j1), td);
}

Rgb<double> MerlBrdf::lookupMultilinear(const Vec3<double>& wi, const Vec3<double>& wo) const {
    HalfDiffAngles a = halfDiffAngles(wi, wo);
    // Index-space coordinates: bin i covers [i, i + 1) and holds its value at the centre i + ½.
    double sh = a.thetaH > 0.0 ? std::sqrt(a.thetaH / kHalfPi) * dims_.thetaH : 0.0;
    double sd = a.thetaD / kHalfPi * dims_.thetaD;
    double phiD = a.phiD < 0.0 ? a.phiD + kPi<double> : a.phiD;
    double xp = phiD / kPi<double> * dims_.phiD - 0.5;
    Partial p;
    if (sh < 0.5) {
        // Between the virtual θh = 0 node (φd-average of the first θh row) and the first bin centre.
        double t = sh / 0.5;
        p = mix(rowAverage(sd), 1.0 - t, rowValue(0, sd, xp), t);
    } else {
        double xh = std::min(sh - 0.5, dims_.thetaH - 1.0);
        int i0 = static_cast<int>(xh);
        int i1 = std::min(i0 + 1, dims_.thetaH - 1);
        double t = xh - i0;
        p = mix(rowValue(i0, sd, xp), 1.0 - t, rowValue(i1, sd, xp), t);
    }
    // Invalid neighbours have weight 0 and the others are renormalised.
    return p.weightSum > 0.0 ? p.sum / p.weightSum : Rgb<double>(0.0);
}

ModelHandle makeMerlModel(std::shared_ptr<const MerlBrdf> table, Interpolation interpolation,
                          const std::string& sourceName, bool sourceConservesEnergy) {
    ModelInfo info;
    info.name = "merl-" + sourceName + "-" + toString(interpolation);
    info.summary = "MERL half/difference table of " + sourceName + ", " + toString(interpolation) + " lookup";
    info.citation = "Matusik et al. 2003, ACM TOG 22(3):759-769; layout of MERLBRDFRead.cpp";
    info.formula = "f = table lookup at (theta_h, theta_d, phi_d), times the channel scale";
    // Nearest-bin lookup takes φd's floating-point noise at the degenerate configurations θh = 0
    // and θd = 0 at face value, as the reference reader does, so a rotation about the normal can
    // move such a pair to another φd bin: it is isotropic except there, and does not claim it.
    info.claims = {.reciprocal = true, .energyConserving = sourceConservesEnergy,
                   .isotropic = interpolation == Interpolation::Multilinear};
    info.tags = {"measured", "tabulated", "merl"};
    return makeLookupModel(std::move(info), [table, interpolation](const Vec3<double>& wi, const Vec3<double>& wo) {
        return table->lookup(wi, wo, interpolation);
    });
}

Rgb<double> merlLookupSpread(const ModelHandle& lookup, const MerlDims& dims, const Vec3<double>& wi,
                             const Vec3<double>& wo) {
    const Rgb<double> centre = lookup.eval(wi, wo);
    const HalfDiffAngles a = halfDiffAngles(wi, wo);
    const double bin[3] = {0.5 * kPi<double> / dims.thetaH, 0.5 * kPi<double> / dims.thetaD, kPi<double> / dims.phiD};
    Rgb<double> spread(0.0);
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            const double thetaH = a.thetaH + (axis == 0 ? sign * bin[0] : 0.0);
            const double thetaD = a.thetaD + (axis == 1 ? sign * bin[1] : 0.0);
            const double phiD = a.phiD + (axis == 2 ? sign * bin[2] : 0.0);
            if (thetaH < 0.0 || thetaD < 0.0) continue;
            const DirectionPair moved = directionsFromHalfDiff(thetaH, a.phiH, thetaD, phiD);
            if (!(moved.wi.z > 0.0) || !(moved.wo.z > 0.0)) continue;
            const Rgb<double> v = lookup.eval(moved.wi, moved.wo);
            for (int c = 0; c < 3; ++c) spread[c] = std::max(spread[c], std::abs(v[c] - centre[c]));
        }
    return spread;
}

double merlMinimumCosine(const MerlDims& dims) { return std::sin(0.5 * (kPi<double> / 2.0) / dims.thetaD); }

}  // namespace shadecheck
