// A ShapeList's packet queries for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA). Each lane runs shape_roots.h's formulas
// operation for operation on double batches (no contraction into FMA: shadecheck::options), so
// it gets the single-ray query's roots to the bit; boxes, whose slab loop branches per axis, run
// lane by lane on the scalar formula.
#include "render/shape_list_kernels.h"

#include <limits>

#include "models/simd.h"
#include "render/shape_list.h"

namespace shadecheck::render {
namespace {

using Arch = xsimd::default_arch;
using Batch = xsimd::batch<double, Arch>;
using Mask = xsimd::batch_bool<double, Arch>;
constexpr int kWidth = int(Batch::size);
static_assert(kPacketSize % kWidth == 0);
constexpr double kInfinity = std::numeric_limits<double>::infinity();

Vec3<Batch> origins(const RayPacket& p, int first) {
    return {Batch::load_aligned(p.originX.data() + first), Batch::load_aligned(p.originY.data() + first),
            Batch::load_aligned(p.originZ.data() + first)};
}
Vec3<Batch> directions(const RayPacket& p, int first) {
    return {Batch::load_aligned(p.directionX.data() + first), Batch::load_aligned(p.directionY.data() + first),
            Batch::load_aligned(p.directionZ.data() + first)};
}

Vec3<Batch> broadcast(const Vec3d& v) { return {Batch(v.x), Batch(v.y), Batch(v.z)}; }

// planeDepth per lane, +∞ where it has none.
[[gnu::always_inline]] inline Batch planeDepths(const PlaneShape& p, const Vec3<Batch>& o, const Vec3<Batch>& d) {
    const Vec3<Batch> n = broadcast(p.normal);
    const Batch nd = dot(n, d);
    const Batch depth = (Batch(p.distance) - dot(n, o)) / nd;
    const Mask valid = !(xsimd::abs(nd) < Batch(kShapeEpsilon)) && depth >= Batch(kDepthTolerance) &&
                       depth <= Batch(kMaxDistance);
    return xsimd::select(valid, depth, Batch(kInfinity));
}

// sphereRoots per lane: the nearer and farther root, and where there are roots at all (before the
// depth-range test that Roots::add applies).
struct SphereRoots {
    Batch nearer, farther;
    Mask meets;
};

// Always inlined: returned through memory, its batches cost a tenth of the query.
[[gnu::always_inline]] inline SphereRoots sphereRootPairs(const SphereShape& s, const Vec3<Batch>& o, const Vec3<Batch>& d) {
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

// Shape numbers within the kernel: planes first, then spheres (ShapeList's tie order); boxes come
// after, lane by lane.
void intersect(const ShapeList& list, const RayPacket& packet, double tMin, PacketHits& hits) {
    alignas(64) LaneDoubles shapeOf;  // a shape number, −1 for none (exact in double)
    const auto& planes = list.planes();
    const auto& spheres = list.spheres();
    const Batch minimum(tMin);
    for (int first = 0; first < kPacketSize; first += kWidth) {
        const Vec3<Batch> o = origins(packet, first), d = directions(packet, first);
        Batch nearest(kInfinity), shape(-1.0);
        for (std::size_t i = 0; i < planes.size(); ++i) {
            const Batch t = planeDepths(planes[i].shape, o, d);
            const Mask nearer = t >= minimum && t < nearest;
            nearest = xsimd::select(nearer, t, nearest);
            shape = xsimd::select(nearer, Batch(double(i)), shape);
        }
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const SphereRoots r = sphereRootPairs(spheres[i].shape, o, d);
            if (xsimd::none(r.meets)) continue;
            // Roots::add keeps a root in the depth range; the first kept one in [tMin, nearest) wins.
            const Mask nearerFirst = r.meets && inDepthRange(r.nearer) && r.nearer >= minimum && r.nearer < nearest;
            const Mask nearerSecond =
                r.meets && !nearerFirst && inDepthRange(r.farther) && r.farther >= minimum && r.farther < nearest;
            nearest = xsimd::select(nearerFirst, r.nearer, xsimd::select(nearerSecond, r.farther, nearest));
            shape = xsimd::select(nearerFirst || nearerSecond, Batch(double(planes.size() + i)), shape);
        }
        nearest.store_aligned(hits.t.data() + first);
        shape.store_aligned(shapeOf.data() + first);
    }
    // Normals: the plane's, or the sphere's sphereNormal, (P − centre)/radius, on batches of each
    // lane's sphere (the other lanes compute with a unit sphere at the origin and keep theirs).
    alignas(64) LaneDoubles centerX{}, centerY{}, centerZ{}, radius;
    radius.fill(1.0);
    for (int k = 0; k < kPacketSize; ++k) {
        const int shape = int(shapeOf[k]);
        hits.object[k] = -1;
        if (shape < 0) continue;
        if (std::size_t(shape) < planes.size()) {
            const auto& p = planes[std::size_t(shape)];
            hits.object[k] = int(p.object);
            continue;
        }
        const auto& s = spheres[std::size_t(shape) - planes.size()];
        hits.object[k] = int(s.object);
        centerX[k] = s.shape.center.x, centerY[k] = s.shape.center.y, centerZ[k] = s.shape.center.z;
        radius[k] = s.shape.radius;
    }
    for (int first = 0; first < kPacketSize; first += kWidth) {
        const Vec3<Batch> c{Batch::load_aligned(centerX.data() + first), Batch::load_aligned(centerY.data() + first),
                            Batch::load_aligned(centerZ.data() + first)};
        const Batch t = Batch::load_aligned(hits.t.data() + first);
        const Vec3<Batch> n = (origins(packet, first) + t * directions(packet, first) - c) / Batch::load_aligned(radius.data() + first);
        n.x.store_aligned(hits.normalX.data() + first);
        n.y.store_aligned(hits.normalY.data() + first);
        n.z.store_aligned(hits.normalZ.data() + first);
    }
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((packet.active >> k) & 1u)) {
            hits.clear(k);
            continue;
        }
        const int shape = int(shapeOf[k]);
        if (shape >= 0 && std::size_t(shape) < planes.size()) {
            const Vec3d& n = planes[std::size_t(shape)].shape.normal;
            hits.normalX[k] = n.x, hits.normalY[k] = n.y, hits.normalZ[k] = n.z;
        }
        if (list.boxes().empty()) continue;
        const Ray ray = packet.ray(k);
        ShapeList::Nearest nearest{hits.t[k], hits.object[k], {hits.normalX[k], hits.normalY[k], hits.normalZ[k]}};
        for (const auto& b : list.boxes()) ShapeList::takeFirstNearer(boxRoots(b.shape, ray), tMin, b.object, nearest);
        if (nearest.object >= 0) hits.set(k, {nearest.t, nearest.object, nearest.normal});
    }
}

std::uint32_t occluded(const ShapeList& list, const RayPacket& packet, double tMin) {
    alignas(64) bool blocked[kPacketSize];
    const Batch minimum(tMin);
    for (int first = 0; first < kPacketSize; first += kWidth) {
        const Vec3<Batch> o = origins(packet, first), d = directions(packet, first);
        const Batch maximum = Batch::load_aligned(packet.tMax.data() + first);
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
        any.store_aligned(blocked + first);
    }
    std::uint32_t result = 0;
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((packet.active >> k) & 1u) || !(packet.tMax[k] > tMin)) continue;
        bool hit = blocked[k];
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
const ShapeListKernels& shapeListKernels<isaOfArch<Arch>()>() {
    static constexpr ShapeListKernels kernels{intersect, occluded};
    return kernels;
}

}  // namespace shadecheck::render
