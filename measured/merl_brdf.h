// A BRDF in the MERL half/difference layout (Matusik et al. 2003; reference reader
// MERLBRDFRead.cpp): isotropic, indexed by (θh, θd, φd) of Rusinkiewicz's parametrisation,
// with its θh square-root mapping, reciprocity fold of φd, −1 invalid marker and RGB scales.
// Facts: shared/reference/brdf-data-and-values.md §1.1.
//
// Storage is planar, as in the file: all R, then all G, then all B, each plane indexed by
// iφd + nφd·(iθd + nθd·iθh). Stored value × channel scale = f in 1/sr. A bin is invalid (not
// measured or below the horizon) when any channel is negative; the lookup returns 0 there.
//
// Bin mappings for dims (Nh, Nd, Nφ) (the reader's, with the standard dims 90, 90, 180):
//   iθh = floor(sqrt(θh/(π/2))·Nh), iθd = floor(θd/(π/2)·Nd), iφd = floor(φd'/π·Nφ),
// where φd' = φd + π when φd < 0 (f is unchanged under φd → φd + π: reciprocity), each clamped
// to [0, N−1]. A table synthesised from a model holds its value at the index-space bin centre
// θh = (π/2)((i+½)/Nh)², θd = (j+½)(π/2)/Nd, φd = (k+½)π/Nφ.
//
// Multilinear lookup interpolates between bin centres in index space (√θh, θd, φd), periodic in
// φd with period π. The θh = 0 degeneracy: at θh = 0 the angle φh is undefined, so φd there is
// floating-point noise, while an isotropic BRDF's value at θh = 0 cannot depend on φd. Below the
// first θh bin centre the lookup therefore blends toward a virtual node at θh = 0 whose value is
// the φd-average of the first θh row: the result is continuous and independent of φd at θh = 0.
// The same holds at θd = 0 (wi = wo: d is the normal), treated the same way in θd. Nearest-bin
// lookup keeps the reader's behaviour there.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "measured/tabulated_brdf.h"
#include "models/model_handle.h"

namespace shadecheck {

struct MerlDims {
    int thetaH = 90, thetaD = 90, phiD = 180;

    std::size_t bins() const {
        return static_cast<std::size_t>(thetaH) * static_cast<std::size_t>(thetaD) * static_cast<std::size_t>(phiD);
    }
    bool operator==(const MerlDims&) const = default;
};

// Stored value × scale = f (sr⁻¹): R 1/1500, G 1.15/1500, B 1.66/1500.
inline constexpr double kMerlScale[3] = {1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0};

// Rusinkiewicz half/difference angles, radians, computed with the reference reader's float64
// order of operations (so bin indices agree with it to the last bit).
struct HalfDiffAngles {
    double thetaH = 0, phiH = 0, thetaD = 0, phiD = 0;
};
HalfDiffAngles halfDiffAngles(const Vec3<double>& wi, const Vec3<double>& wo);

// The inverse: wi and wo for the given half/difference angles.
struct DirectionPair {
    Vec3<double> wi, wo;
};
DirectionPair directionsFromHalfDiff(double thetaH, double phiH, double thetaD, double phiD);

struct MerlBin {
    int thetaH = 0, thetaD = 0, phiD = 0;
    std::size_t flat = 0;
};
// The reference reader's bin of a direction pair (truncation, clamping, φd fold).
MerlBin merlBin(const HalfDiffAngles& angles, const MerlDims& dims);

class MerlBrdf {
public:
    // `stored` holds 3·dims.bins() values, planar. Throws std::invalid_argument naming the field
    // when a dimension is not positive or the size does not match.
    MerlBrdf(MerlDims dims, std::vector<double> stored);

    // Samples `model` at every bin centre (valid bins: both directions strictly above the
    // horizon; the others get −1 in every channel).
    static MerlBrdf synthesize(const ModelHandle& model, MerlDims dims = {});

    const MerlDims& dims() const { return dims_; }
    const std::vector<double>& stored() const { return stored_; }
    std::size_t flatIndex(int thetaH, int thetaD, int phiD) const;
    bool isValid(std::size_t flat) const;
    std::size_t validCount() const;
    // The scaled value of one bin (f in sr⁻¹), 0 when invalid.
    Rgb<double> binValue(std::size_t flat) const;

    // 0 when wi or wo is at or below the horizon.
    Rgb<double> lookup(const Vec3<double>& wi, const Vec3<double>& wo, Interpolation interpolation) const;

    std::size_t memoryBytes() const { return stored_.size() * sizeof(double); }

private:
    Rgb<double> lookupNearest(const Vec3<double>& wi, const Vec3<double>& wo) const;
    Rgb<double> lookupMultilinear(const Vec3<double>& wi, const Vec3<double>& wo) const;

public:
    // A weighted sum over valid bins and the sum of their weights (sum/weightSum is the value).
    struct Partial {
        Rgb<double> sum{0.0};
        double weightSum = 0.0;
    };

private:
    Partial phiValue(int i, int j, double phiDCoord) const;    // φd-interpolated at bins (i, j)
    Partial phiAverage(int i, int j) const;                    // mean over φd at bins (i, j)
    Partial rowValue(int i, double thetaDIndex, double phiDCoord) const;  // θd, φd-interpolated in row i
    Partial rowAverage(double thetaDIndex) const;              // the virtual θh = 0 node

    MerlDims dims_;
    std::vector<double> stored_;
};

// The table as a model named "merl-<source>-<interpolation>". Claims: reciprocal (the fold);
// isotropic for the multilinear lookup only (nearest bin follows φd's noise at θh = 0 and θd = 0);
// energy conservation as the source claims it.
ModelHandle makeMerlModel(std::shared_ptr<const MerlBrdf> table, Interpolation interpolation,
                          const std::string& sourceName, bool sourceConservesEnergy);

// What a table of these dimensions is good for as a reference. Its interpolation error is not
// known, but it cannot much exceed the variation of f between the nodes that bracket a point:
// the largest change of `lookup` at (wi, wo) when θh, θd or φd moves by one bin (the bracketing
// bin centres are at most one bin away).
Rgb<double> merlLookupSpread(const ModelHandle& lookup, const MerlDims& dims, const Vec3<double>& wi,
                             const Vec3<double>& wo);
// The smallest cosine the table resolves: its last θd bin centre is half a bin from the horizon;
// closer, a lookup only clamps.
double merlMinimumCosine(const MerlDims& dims);

}  // namespace shadecheck
