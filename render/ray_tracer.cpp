#include "render/ray_tracer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "render/embree_lanes.h"
#include "render/embree_packet.h"
#include "render/triangle_hits.h"
#include "render/triangle_refinement.h"

namespace shadecheck::render {
namespace {

// The double-precision rays travel beside Embree's float rays (Embree's documented way of passing
// per-ray data to user geometry: extend the intersect context), indexed by the ray's id: packet
// ray k carries id k, a single ray id 0. A callback's lane is not the ray's index in the query:
// without a native 16-wide kernel (no AVX-512, or a lower ISA forced), Embree splits a 16-ray
// packet into 8- or 4-wide packets through its ray-stream path, and the callbacks for rays 8-15
// see them in lanes 0-7 (callbackRay).
struct DoubleContext {
    RTCIntersectContext base;
    const Ray* single = nullptr;        // a single ray's query,
    const RayPacket* packet = nullptr;  // or a packet's
    const double* tMax = nullptr;       // per lane
    double tMin = 0.0;
    // Best user-geometry hit so far, per ray (t and normal are valid where bestGeometry is set;
    // left uninitialised otherwise: zeroing them for every query was a measurable cost).
    double bestT[kPacketSize];
    double bestNormal[kPacketSize][3];
    std::array<unsigned, kPacketSize> bestGeometry;

    DoubleContext(const Ray* r, const double* maxima, double minimum) : single(r), tMax(maxima), tMin(minimum) {
        rtcInitIntersectContext(&base);
        bestGeometry.fill(RTC_INVALID_GEOMETRY_ID);
    }
    DoubleContext(const RayPacket& p, const double* maxima, double minimum) : DoubleContext(nullptr, maxima, minimum) {
        packet = &p;
    }
    Ray ray(unsigned r) const { return packet ? packet->ray(int(r)) : *single; }
};

Roots shapeRoots(const Primitive& p, const Ray& ray) {
    switch (p.shape) {
        case ShapeType::Sphere:
            return sphereRoots(p.sphere, ray);
        case ShapeType::Plane:
            break;  // tested beside the BVH, never user geometry
        case ShapeType::Box:
            return boxRoots(p.box, ray);
        case ShapeType::Mesh: break;
    }
    return {};
}

void boundsCallback(const RTCBoundsFunctionArguments* args) {
    const auto& p = *static_cast<const Primitive*>(args->geometryUserPtr);
    Vec3d lo{-kMaxDistance, -kMaxDistance, -kMaxDistance}, hi{kMaxDistance, kMaxDistance, kMaxDistance};
    if (p.shape == ShapeType::Sphere) {
        const double r = p.sphere.radius;
        lo = p.sphere.center - Vec3d{r, r, r};
        hi = p.sphere.center + Vec3d{r, r, r};
    } else if (p.shape == ShapeType::Box) {
        lo = p.box.lower;
        hi = p.box.upper;
    }
    // Pad outward by a relative float step so float bounds never cut a double-precision hit.
    auto down = [](double v) { return std::nextafter(std::nextafter(float(v), -INFINITY), -INFINITY); };
    auto upward = [](double v) { return std::nextafter(std::nextafter(float(v), INFINITY), INFINITY); };
    args->bounds_o->lower_x = down(lo.x);
    args->bounds_o->lower_y = down(lo.y);
    args->bounds_o->lower_z = down(lo.z);
    args->bounds_o->upper_x = upward(hi.x);
    args->bounds_o->upper_y = upward(hi.y);
    args->bounds_o->upper_z = upward(hi.z);
}

// The index into DoubleContext's per-ray arrays of the ray in `lane` of a callback's packet: the id
// every query sets (below kPacketSize), which Embree carries through its splitting.
unsigned callbackRay(RTCRayN* ray, unsigned n, unsigned lane) { return RTCRayN_id(ray, n, lane); }

void intersectCallback(const RTCIntersectFunctionNArguments* args) {
    auto* ctx = reinterpret_cast<DoubleContext*>(args->context);
    const auto& p = *static_cast<const Primitive*>(args->geometryUserPtr);
    const unsigned n = args->N;
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
    for (unsigned lane = 0; lane < n; ++lane) {
        if (args->valid[lane] != -1) continue;
        const unsigned r = callbackRay(ray, n, lane);
        const unsigned geometry = RTCHitN_geomID(hit, n, lane);
        double best = ctx->tMax[r];
        if (geometry != RTC_INVALID_GEOMETRY_ID)
            best = geometry == ctx->bestGeometry[r] ? ctx->bestT[r] : double(RTCRayN_tfar(ray, n, lane));
        const Roots roots = shapeRoots(p, ctx->ray(r));
        for (int k = 0; k < roots.count; ++k) {
            if (roots.t[k] >= ctx->tMin && roots.t[k] < best) {
                ctx->bestT[r] = roots.t[k];
                ctx->bestNormal[r][0] = roots.normal[k].x;
                ctx->bestNormal[r][1] = roots.normal[k].y;
                ctx->bestNormal[r][2] = roots.normal[k].z;
                ctx->bestGeometry[r] = p.object;
                RTCRayN_tfar(ray, n, lane) = std::nextafter(float(roots.t[k]), INFINITY);
                RTCHitN_geomID(hit, n, lane) = p.object;
                RTCHitN_primID(hit, n, lane) = args->primID;
                RTCHitN_instID(hit, n, lane, 0) = RTC_INVALID_GEOMETRY_ID;
                RTCHitN_u(hit, n, lane) = RTCHitN_v(hit, n, lane) = 0.0f;
                RTCHitN_Ng_x(hit, n, lane) = float(roots.normal[k].x);
                RTCHitN_Ng_y(hit, n, lane) = float(roots.normal[k].y);
                RTCHitN_Ng_z(hit, n, lane) = float(roots.normal[k].z);
                break;
            }
        }
    }
}

void occludedCallback(const RTCOccludedFunctionNArguments* args) {
    auto* ctx = reinterpret_cast<DoubleContext*>(args->context);
    const auto& p = *static_cast<const Primitive*>(args->geometryUserPtr);
    if (!p.castsShadow) return;
    const unsigned n = args->N;
    for (unsigned lane = 0; lane < n; ++lane) {
        if (args->valid[lane] != -1) continue;
        const unsigned r = callbackRay(args->ray, n, lane);
        const Roots roots = shapeRoots(p, ctx->ray(r));
        for (int k = 0; k < roots.count; ++k) {
            if (roots.t[k] > ctx->tMin && roots.t[k] < ctx->tMax[r]) {
                RTCRayN_tfar(args->ray, n, lane) = -INFINITY;
                break;
            }
        }
    }
}

// The vertices of triangle `prim`, the stored floats as doubles.
struct TriangleVertices {
    Vec3d a, b, c;
};
TriangleVertices verticesOf(const Mesh& mesh, unsigned prim) {
    const auto& tri = mesh.triangles[prim];
    return {vecCast<double>(mesh.vertices[tri[0]]), vecCast<double>(mesh.vertices[tri[1]]),
            vecCast<double>(mesh.vertices[tri[2]])};
}

RTCRay floatRay(const Ray& ray, double tMin, double tMax, unsigned mask) {
    RTCRay r{};
    r.org_x = float(ray.origin.x);
    r.org_y = float(ray.origin.y);
    r.org_z = float(ray.origin.z);
    r.dir_x = float(ray.direction.x);
    r.dir_y = float(ray.direction.y);
    r.dir_z = float(ray.direction.z);
    r.tnear = float(tMin);
    r.tfar = farFloat(tMax);
    r.mask = mask;
    r.time = 0.0f;
    r.flags = 0;
    return r;
}

}  // namespace

const TriangleHitKernels& triangleHitKernelsFor(Isa isa) {
    return withKernelIsa(isa,
                         [](auto kernel) -> const TriangleHitKernels& { return triangleHitKernels<kernel.value>(); });
}

const EmbreeLaneKernels& embreeLaneKernelsFor(Isa isa) {
    return withKernelIsa(isa,
                         [](auto kernel) -> const EmbreeLaneKernels& { return embreeLaneKernels<kernel.value>(); });
}

RayTracer::RayTracer(const Scene& scene, Isa isa, Acceleration acceleration)
    : isa_(isa),
      device_(isa),
      planes_(ShapeList::planesOf(scene, isa)),
      embreeLanes_(&embreeLaneKernelsFor(isa)),
      triangleHits_(&triangleHitKernelsFor(isa)) {
    if (acceleration == Acceleration::Automatic && ShapeList::suits(scene)) {
        shapes_.emplace(scene, isa);
        return;
    }
    RTCDevice device = device_.get();
    scene_ = SceneHandle(rtcNewScene(device));
    rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);
    primitives_.reserve(scene.objects.size());
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& o = scene.objects[k];
        Primitive p;
        p.shape = o.shape;
        p.sphere = sphereOf(o);
        p.box = boxOf(o);
        p.mesh = o.mesh.get();
        if (p.mesh && p.mesh->smooth) {
            p.unitNormals.reserve(p.mesh->normals.size());
            for (const auto& n : p.mesh->normals) p.unitNormals.push_back(normalize(vecCast<double>(n)));
        }
        p.object = static_cast<unsigned>(k);
        p.castsShadow = !o.noShadow;
        primitives_.push_back(std::move(p));
    }
    for (auto& p : primitives_) {
        // Planes are unbounded, so a BVH cannot cull them and their infinite boxes would spoil the
        // bounds of everything else: they are tested apart, in double (POV-Ray too keeps infinite
        // objects out of its bounding hierarchy).
        if (p.shape == ShapeType::Plane) continue;
        GeometryHandle geometry;
        if (p.shape == ShapeType::Mesh) {
            geometry = GeometryHandle(rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE));
            auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
                geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), p.mesh->vertices.size()));
            auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
                geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), p.mesh->triangles.size()));
            device_.check("allocating mesh buffers");
            for (std::size_t v = 0; v < p.mesh->vertices.size(); ++v) {
                vertices[3 * v] = p.mesh->vertices[v].x;
                vertices[3 * v + 1] = p.mesh->vertices[v].y;
                vertices[3 * v + 2] = p.mesh->vertices[v].z;
            }
            for (std::size_t t = 0; t < p.mesh->triangles.size(); ++t)
                for (int c = 0; c < 3; ++c) indices[3 * t + c] = p.mesh->triangles[t][c];
        } else {
            geometry = GeometryHandle(rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER));
            holdsUserGeometry_ = true;
            rtcSetGeometryUserPrimitiveCount(geometry.get(), 1);
            rtcSetGeometryUserData(geometry.get(), &p);
            rtcSetGeometryBoundsFunction(geometry.get(), boundsCallback, nullptr);
            rtcSetGeometryIntersectFunction(geometry.get(), intersectCallback);
            rtcSetGeometryOccludedFunction(geometry.get(), occludedCallback);
        }
        rtcSetGeometryMask(geometry.get(), kMaskVisible | (p.castsShadow ? kMaskShadow : 0u));
        rtcCommitGeometry(geometry.get());
        rtcAttachGeometryByID(scene_.get(), geometry.get(), p.object);
        device_.check("building the geometry of object " + std::to_string(p.object));
    }
    rtcCommitScene(scene_.get());
    device_.check("committing the scene");
    box_ = sceneBox(scene_.get());
}

namespace {

// The hit Embree found for lane `lane` of a query, with a mesh hit refined in double precision,
// written into `hit` (in place: small structs copied through memory right after being written
// stall on store forwarding in this loop); false for none.
bool finishHit(const std::vector<Primitive>& primitives, const Ray& ray, double tMin, unsigned geometry, unsigned prim,
               float tFar, float uFloat, float vFloat, const DoubleContext& ctx, int lane, Hit& hit) {
    if (geometry == RTC_INVALID_GEOMETRY_ID) return false;
    const Primitive& p = primitives[geometry];
    hit.object = int(geometry);
    if (p.shape != ShapeType::Mesh) {
        hit.t = ctx.bestT[lane];
        hit.normal = {ctx.bestNormal[lane][0], ctx.bestNormal[lane][1], ctx.bestNormal[lane][2]};
        return true;
    }
    // Refined in double (triangle_refinement.h); Embree's float answer where that misses.
    const TriangleVertices tri = verticesOf(*p.mesh, prim);
    const TriangleRoot<double> root = triangleRoot(tri.a, tri.b, tri.c, ray.origin, ray.direction);
    const bool refined = root.hit && root.t >= tMin;
    const double u = refined ? root.u : double(uFloat), v = refined ? root.v : double(vFloat);
    hit.t = refined ? root.t : double(tFar);
    if (!p.mesh->smooth) {
        hit.normal = flatNormal(tri.a, tri.b, tri.c);
    } else {
        const auto& corners = p.mesh->triangles[prim];
        hit.normal =
            smoothNormal(p.unitNormals[corners[0]], p.unitNormals[corners[1]], p.unitNormals[corners[2]], u, v);
    }
    return true;
}

// Lane k of `lanes`: triangle `prim` of mesh primitive `p` and Embree's float hit on it.
void gatherTriangle(const Primitive& p, unsigned prim, float tFar, float u, float v, int k, TriangleLanes& lanes) {
    const TriangleVertices tri = verticesOf(*p.mesh, prim);
    lanes.ax[k] = tri.a.x, lanes.ay[k] = tri.a.y, lanes.az[k] = tri.a.z;
    lanes.bx[k] = tri.b.x, lanes.by[k] = tri.b.y, lanes.bz[k] = tri.b.z;
    lanes.cx[k] = tri.c.x, lanes.cy[k] = tri.c.y, lanes.cz[k] = tri.c.z;
    lanes.tFloat[k] = tFar, lanes.uFloat[k] = u, lanes.vFloat[k] = v;
    if (!p.mesh->smooth) {
        lanes.n0x[k] = lanes.n0y[k] = lanes.n0z[k] = lanes.n1x[k] = lanes.n1y[k] = lanes.n1z[k] = 0.0;
        lanes.n2x[k] = lanes.n2y[k] = lanes.n2z[k] = 0.0;
        lanes.smooth &= ~(1u << k);
        return;
    }
    const auto& corners = p.mesh->triangles[prim];
    const Vec3d& n0 = p.unitNormals[corners[0]];
    const Vec3d& n1 = p.unitNormals[corners[1]];
    const Vec3d& n2 = p.unitNormals[corners[2]];
    lanes.n0x[k] = n0.x, lanes.n0y[k] = n0.y, lanes.n0z[k] = n0.z;
    lanes.n1x[k] = n1.x, lanes.n1y[k] = n1.y, lanes.n1z[k] = n1.z;
    lanes.n2x[k] = n2.x, lanes.n2y[k] = n2.y, lanes.n2z[k] = n2.z;
    lanes.smooth |= 1u << k;
}

// Lane `from`'s values copied into every lane of `to`.
void copyToOtherLanes(int from, std::uint32_t to, TriangleLanes& lanes) {
    for (LaneDoubles* a : {&lanes.ax,  &lanes.ay,  &lanes.az,  &lanes.bx,  &lanes.by,     &lanes.bz,     &lanes.cx,
                           &lanes.cy,  &lanes.cz,  &lanes.n0x, &lanes.n0y, &lanes.n0z,    &lanes.n1x,    &lanes.n1y,
                           &lanes.n1z, &lanes.n2x, &lanes.n2y, &lanes.n2z, &lanes.tFloat, &lanes.uFloat, &lanes.vFloat})
        for (std::uint32_t rest = to; rest; rest &= rest - 1) (*a)[std::countr_zero(rest)] = (*a)[from];
}

// `hit` (found or not) becomes the plane's if the plane is nearer (the plane on a tie); whether
// there is a hit after.
bool takeNearer(bool found, Hit& hit, const std::optional<Hit>& plane) {
    if (!plane || (found && hit.t < plane->t)) return found;
    hit = *plane;
    return true;
}

}  // namespace

std::optional<Hit> RayTracer::intersect(const Ray& ray, double tMin) const {
    if (shapes_) return shapes_->intersect(ray, tMin);
    const std::optional<Hit> plane = planes_.intersect(ray, tMin);
    // User geometry accepts only roots nearer than the plane.
    const double tPlane = plane ? plane->t : std::numeric_limits<double>::infinity();
    DoubleContext ctx(&ray, &tPlane, tMin);
    RTCRayHit rayhit{};
    rayhit.ray = floatRay(ray, tMin, std::numeric_limits<double>::infinity(), kMaskVisible);
    rayhit.ray.tfar = farEnd(tPlane);
    rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_.get(), &ctx.base, &rayhit);
    Hit hit;
    const bool found = finishHit(primitives_, ray, tMin, rayhit.hit.geomID, rayhit.hit.primID, rayhit.ray.tfar,
                                 rayhit.hit.u, rayhit.hit.v, ctx, 0, hit);
    if (!takeNearer(found, hit, plane)) return std::nullopt;
    return hit;
}

bool RayTracer::occluded(const Ray& ray, double tMin, double tMax) const {
    if (shapes_) return shapes_->occluded(ray, tMin, tMax);
    if (!(tMax > tMin)) return false;
    if (planes_.occluded(ray, tMin, tMax)) return true;
    DoubleContext ctx(&ray, &tMax, tMin);
    RTCRay r = floatRay(ray, tMin, tMax, kMaskShadow);
    rtcOccluded1(scene_.get(), &ctx.base, &r);
    return r.tfar == -INFINITY;
}

void RayTracer::intersect(const RayPacket& packet, double tMin, PacketHits& hits) const {
    if (shapes_) return shapes_->intersect(packet, tMin, hits);
    // The nearest plane hit per lane, which a BVH hit replaces where it is nearer (the plane on a
    // tie, as takeNearer); user geometry accepts only roots nearer than it.
    planes_.intersect(packet, tMin, hits);
    alignas(64) LaneDoubles tMax;
    alignas(64) int valid[kPacketSize];
    alignas(64) RTCRayHit16 rayhit;
    if (!embreeLanes_->primary(rayhit, valid, packet, tMin, hits, tMax, box_ ? &*box_ : nullptr)) return;
    DoubleContext ctx(packet, tMax.data(), tMin);
    ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, scene_.get(), &ctx.base, &rayhit);
    // User geometry's hits are final; mesh hits are gathered and refined together.
    TriangleLanes triangles;
    std::uint32_t meshLanes = 0;
    for (int k = 0; k < kPacketSize; ++k) {
        const unsigned geometry = rayhit.hit.geomID[k];
        if (geometry == RTC_INVALID_GEOMETRY_ID) continue;  // inactive lanes too
        const Primitive& p = primitives_[geometry];
        if (p.shape == ShapeType::Mesh) {
            gatherTriangle(p, rayhit.hit.primID[k], rayhit.ray.tfar[k], rayhit.hit.u[k], rayhit.hit.v[k], k, triangles);
            meshLanes |= 1u << k;
            continue;
        }
        Hit hit;
        finishHit(primitives_, packet.ray(k), tMin, geometry, rayhit.hit.primID[k], rayhit.ray.tfar[k], rayhit.hit.u[k],
                  rayhit.hit.v[k], ctx, k, hit);
        if (!hits.hit(k) || hit.t < hits.t[k]) hits.set(k, hit);
    }
    if (!meshLanes) return;
    // The lanes not refined compute on a copy of a refined one's triangle.
    copyToOtherLanes(std::countr_zero(meshLanes), ~meshLanes & ((1u << kPacketSize) - 1u), triangles);
    RefinedHits refined;
    triangleHits_->refine(packet, tMin, triangles, refined);
    for (std::uint32_t lanes = meshLanes; lanes; lanes &= lanes - 1) {
        const int k = std::countr_zero(lanes);
        if (hits.hit(k) && !(refined.t[k] < hits.t[k])) continue;  // the plane is nearer, or ties
        hits.set(
            k, {refined.t[k], int(rayhit.hit.geomID[k]), {refined.normalX[k], refined.normalY[k], refined.normalZ[k]}});
    }
}

std::uint32_t RayTracer::occluded(const RayPacket& packet, double tMin) const {
    if (shapes_) return shapes_->occluded(packet, tMin);
    // Lanes a shadow-casting plane blocks need no BVH query, nor lanes with an empty window.
    const std::uint32_t byPlane = planes_.occluded(packet, tMin);
    alignas(64) int valid[kPacketSize];
    alignas(64) RTCRay16 rays;
    if (!embreeLanes_->shadow(rays, valid, packet, packet.active & ~byPlane, tMin, box_ ? &*box_ : nullptr))
        return byPlane;
    DoubleContext ctx(packet, packet.tMax.data(), tMin);
    ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcOccluded16(valid, scene_.get(), &ctx.base, &rays);
    return byPlane | embreeLanes_->blocked(rays, valid);
}

}  // namespace shadecheck::render
