// A ShapeList's packet queries for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA). Each lane runs shape_roots.h's formulas
// operation for operation on double batches (no contraction into FMA: shadecheck::options), so
// it gets the single-ray query's roots to the bit; boxes, whose slab loop branches per axis, run
// lane by lane on the scalar formula.
#include "render/shape_list_kernels.h"

#include <limits>

#include "render/packet_batches.h"
#include "render/shape_list.h"

namespace shadecheck::render {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// planeDepth per lane, +∞ where it has none.
[[gnu::always_inline]] inline Batch planeDepths(const PlaneShape& p, const Vec3<Batch>& o, const Vec3<Batch>& d) {
    const Vec3<Batch> n = broadcast(p.normal);
    const Batch nd = dot(n, d);
    const Batch depth = (Batch(p.distance) - dot(n, o)) / nd;
    const Mask valid =
        !(xsimd::abs(nd) < Batch(kShapeEpsilon)) && depth >= Batch(kDepthTolerance) && depth <= Batch(kMaxDistance);
    return xsimd::select(valid, depth, Batch(kInfinity));
}

// sphereRoots per lane: the nearer and farther root, and where there are roots at all (before the
// depth-range test that Roots::add applies).
struct SphereRoots {
    Batch nearer, farther;
    Mask meets;
};

// Always inlined: returned through memory, its batches cost a tenth of the query.
[[gnu::always_inline]] inline SphereRoots sphereRootPairs(const SphereShape& s, const Vec3<Batch>& o,
                                                          const Vec3<Batch>& d) {
    const Vec3<Batch> oc = broadcast(s.center) - o;
    const Batch ocSquared = dot(oc, oc);
    const Batch tClosest = dot(oc, d);
    const Batch r2(s.radius * s.radius);
    const Batch halfChord2 = r2 - ocSquared + tClosest * tClosest;
    const Mask meets = !(ocSquared >= r2 && tClosest < Batch(kShapeEpsilon)) && halfChord2 > Batch(kShapeEpsilon);
    const Batch halfChord = xsimd::sqrt(halfChord2);
    return {tClosest - halfChord, tClosest + halfChord, meets};
}

Mask inDepthRange(const Batch& t) { return t > Batch(kDepthTolerance) && t < Batch(kMaxDistance); }

// Planes, then spheres, in ShapeList's tie order; boxes after, lane by lane. Each lane's nearest
// shape is tracked as its object's number (exact in double), and its normal is computed once, for
// the shape that won it, on batches: a sphere's sphereNormal, (P − centre)/radius, or the plane's.
void intersect(const ShapeList& list, const RayPacket& packet, double tMin, PacketHits& hits) {
    alignas(64) LaneDoubles objectOf;
    const Batch minimum(tMin);
    for (int c = 0; c < kChunks; ++c) {
        const Vec3<Batch> o = origins(packet, c), d = directions(packet, c);
        Batch nearest(kInfinity), object(-1.0);
        for (const auto& p : list.planes()) {
            const Batch t = planeDepths(p.shape, o, d);
            const Mask nearer = t >= minimum && t < nearest;
            nearest = xsimd::select(nearer, t, nearest);
            object = xsimd::select(nearer, Batch(double(p.object)), object);
        }
        for (const auto& s : list.spheres()) {
            const SphereRoots r = sphereRootPairs(s.shape, o, d);
            if (xsimd::none(r.meets)) continue;
            // Roots::add keeps a root in the depth range; the first kept one in [tMin, nearest) wins.
            const Mask nearerFirst = r.meets && inDepthRange(r.nearer) && r.nearer >= minimum && r.nearer < nearest;
            const Mask nearerSecond =
                r.meets && !nearerFirst && inDepthRange(r.farther) && r.farther >= minimum && r.farther < nearest;
            nearest = xsimd::select(nearerFirst, r.nearer, xsimd::select(nearerSecond, r.farther, nearest));
            object = xsimd::select(nearerFirst || nearerSecond, Batch(double(s.object)), object);
        }
        Vec3<Batch> normal{Batch(0.0), Batch(0.0), Batch(0.0)};
        for (const auto& p : list.planes()) {
            const Mask won = object == Batch(double(p.object));
            if (xsimd::none(won)) continue;
            normal = {xsimd::select(won, Batch(p.shape.normal.x), normal.x),
                      xsimd::select(won, Batch(p.shape.normal.y), normal.y),
                      xsimd::select(won, Batch(p.shape.normal.z), normal.z)};
        }
        for (const auto& s : list.spheres()) {
            const Mask won = object == Batch(double(s.object));
            if (xsimd::none(won)) continue;
            const Vec3<Batch> n = (o + nearest * d - broadcast(s.shape.center)) / Batch(s.shape.radius);
            normal = {xsimd::select(won, n.x, normal.x), xsimd::select(won, n.y, normal.y),
                      xsimd::select(won, n.z, normal.z)};
        }
        store(nearest, hits.t, c);
        store(object, objectOf, c);
        store(normal, hits.normalX, hits.normalY, hits.normalZ, c);
    }
    for (int k = 0; k < kPacketSize; ++k) hits.object[k] = (packet.active >> k) & 1u ? int(objectOf[k]) : -1;
    if (list.boxes().empty()) return;
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((packet.active >> k) & 1u)) continue;
        const Ray ray = packet.ray(k);
        ShapeList::Nearest nearest{hits.t[k], hits.object[k], {hits.normalX[k], hits.normalY[k], hits.normalZ[k]}};
        for (const auto& b : list.boxes()) ShapeList::takeFirstNearer(boxRoots(b.shape, ray), tMin, b.object, nearest);
        if (nearest.object >= 0) hits.set(k, {nearest.t, nearest.object, nearest.normal});
    }
}

std::uint32_t occluded(const ShapeList& list, const RayPacket& packet, double tMin) {
    std::uint32_t result = 0;
    const Batch minimum(tMin);
    for (int c = 0; c < kChunks; ++c) {
        const Vec3<Batch> o = origins(packet, c), d = directions(packet, c);
        const Batch maximum = load(packet.tMax, c);
        Mask any(false);
        for (const auto& p : list.planes()) {
            if (!p.castsShadow) continue;
            const Batch t = planeDepths(p.shape, o, d);
            any = any || (t > minimum && t < maximum);
        }
        for (const auto& s : list.spheres()) {
            if (xsimd::all(any)) break;  // as Embree, which stops at the first blocker
            if (!s.castsShadow) continue;
            const SphereRoots r = sphereRootPairs(s.shape, o, d);
            const Mask nearerWithin = inDepthRange(r.nearer) && r.nearer > minimum && r.nearer < maximum;
            const Mask fartherWithin = inDepthRange(r.farther) && r.farther > minimum && r.farther < maximum;
            any = any || (r.meets && (nearerWithin || fartherWithin));
        }
        result |= bitsOf(any, c);
    }
    // A window with tMax ≤ tMin holds no root, so these lanes are never blocked.
    result &= packet.active;
    if (list.boxes().empty()) return result;
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((packet.active >> k) & 1u) || !(packet.tMax[k] > tMin)) continue;
        bool hit = (result >> k) & 1u;
        for (const auto& b : list.boxes()) {
            if (hit) break;
            hit = b.castsShadow && ShapeList::anyWithin(boxRoots(b.shape, packet.ray(k)), tMin, packet.tMax[k]);
        }
        if (hit) result |= 1u << k;
    }
    return result;
}

}  // namespace

template <>
const ShapeListKernels& shapeListKernels<kKernelIsa>() {
    static constexpr ShapeListKernels kernels{intersect, occluded};
    return kernels;
}

}  // namespace shadecheck::render
