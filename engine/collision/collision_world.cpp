// SPDX-License-Identifier: Apache-2.0
#include "collision/collision_world.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>

namespace ts::collision {

namespace {

// Each shape is a convex "core" swept by a sphere of radius `rounding`: spheres are points,
// capsules segments, everything else (boxes, cylinders, hulls) has rounding 0. Distances are
// computed between the cores (GJK, EPA when they overlap) and the roundings subtracted, which
// is exact for all our shapes; pairs of two rounded shapes are solved in closed form.
enum class Core : std::uint8_t { Point, Segment, Convex };

btVector3 toBt(const Eigen::Vector3d& v) {
    return {v.x(), v.y(), v.z()};
}
Eigen::Vector3d toEigen(const btVector3& v) {
    return {v.x(), v.y(), v.z()};
}
btTransform toBt(const geometry::Pose& p) {
    const Eigen::Quaterniond& q = p.orientation;
    return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(p.position));
}

std::uint64_t pairKey(ObjectId a, ObjectId b) {
    auto x = static_cast<std::uint32_t>(a), y = static_cast<std::uint32_t>(b);
    if (x > y) std::swap(x, y);
    return (std::uint64_t(x) << 32) | y;
}
std::uint64_t groupKey(Group a, Group b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
}

// Closest points between segments p1q1 and p2q2 (Ericson, Real-Time Collision Detection 5.1.9).
void closestSegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                           const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                           Eigen::Vector3d& c1, Eigen::Vector3d& c2) {
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double eps = 1e-18;
    double s = 0.0, t = 0.0;
    if (a <= eps && e <= eps) {
        c1 = p1;
        c2 = p2;
        return;
    }
    if (a <= eps) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= eps) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    c1 = p1 + d1 * s;
    c2 = p2 + d2 * t;
}

struct Object {
    std::unique_ptr<btCollisionObject> co;
    std::unique_ptr<btConvexShape> shape;
    geometry::Shape geom;
    ObjectInfo info;
    geometry::Pose pose;
    Core core = Core::Convex;
    double rounding = 0.0;
    double halfLength = 0.0; // capsule core half length along local z
    bool enabled = true;
    std::uint64_t version = 0;

    void segment(Eigen::Vector3d& a, Eigen::Vector3d& b) const {
        const Eigen::Vector3d axis = pose.rotate(Eigen::Vector3d(0.0, 0.0, halfLength));
        a = pose.position - axis;
        b = pose.position + axis;
    }
};

std::unique_ptr<btConvexShape> makeShape(const geometry::Shape& shape, Core& core, double& rounding,
                                         double& halfLength) {
    core = Core::Convex;
    rounding = 0.0;
    halfLength = 0.0;
    std::unique_ptr<btConvexShape> out;
    if (const auto* b = std::get_if<geometry::Box>(&shape)) {
        out = std::make_unique<btBoxShape>(toBt(b->halfExtents()));
    } else if (const auto* c = std::get_if<geometry::Cylinder>(&shape)) {
        out = std::make_unique<btCylinderShapeZ>(btVector3(c->radius, c->radius, 0.5 * c->height));
    } else if (const auto* s = std::get_if<geometry::Sphere>(&shape)) {
        core = Core::Point;
        rounding = s->radius;
        return std::make_unique<btSphereShape>(s->radius);
    } else if (const auto* cap = std::get_if<geometry::Capsule>(&shape)) {
        core = Core::Segment;
        rounding = cap->radius;
        halfLength = 0.5 * cap->length;
        return std::make_unique<btCapsuleShapeZ>(cap->radius, cap->length);
    } else if (const auto* m = std::get_if<geometry::Mesh>(&shape)) {
        auto hull = std::make_unique<btConvexHullShape>();
        if (m->data && !m->data->vertices.empty()) {
            // The exact hull's vertices, so GJK's support loop runs over few points.
            std::vector<double> coords;
            coords.reserve(3 * m->data->vertices.size());
            for (const auto& v : m->data->vertices)
                coords.insert(coords.end(), {v.x(), v.y(), v.z()});
            btConvexHullComputer computer;
            computer.compute(coords.data(), 3 * sizeof(double),
                             static_cast<int>(m->data->vertices.size()), 0.0, 0.0);
            if (computer.vertices.size() >= 4) {
                for (int i = 0; i < computer.vertices.size(); ++i)
                    hull->addPoint(computer.vertices[i], false);
            } else {
                for (const auto& v : m->data->vertices)
                    hull->addPoint(toBt(v), false);
            }
            hull->recalcLocalAabb();
        } else {
            hull->addPoint(btVector3(0, 0, 0));
        }
        out = std::move(hull);
    }
    out->setMargin(0.0);
    return out;
}

struct AabbCollector : btBroadphaseAabbCallback {
    std::vector<const btCollisionObject*>* out;
    explicit AabbCollector(std::vector<const btCollisionObject*>* o) : out(o) {}
    bool process(const btBroadphaseProxy* proxy) override {
        out->push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject));
        return true;
    }
};

} // namespace

struct CollisionWorld::Impl {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btCollisionWorld world{&dispatcher, &broadphase, &config};
    std::vector<std::unique_ptr<Object>> objects; // index = ObjectId; removed = null
    std::size_t live = 0;
    std::unordered_set<std::uint64_t> allowedPairs;
    std::unordered_set<std::uint64_t> allowedGroups;
    std::uint64_t clock = 0;

    struct Cached {
        std::uint64_t va, vb;
        double tolerance;
        double distance;
    };
    mutable std::unordered_map<std::uint64_t, Cached> cache;
    mutable std::vector<const btCollisionObject*> scratch;

    Object* get(ObjectId id) const {
        const auto i = static_cast<std::size_t>(id);
        return i < objects.size() ? objects[i].get() : nullptr;
    }
    Object& at(ObjectId id) const {
        Object* o = get(id);
        assert(o && "unknown collision object");
        return *o;
    }
    static ObjectId idOf(const btCollisionObject* co) {
        return ObjectId{static_cast<std::uint32_t>(co->getUserIndex())};
    }

    bool pairAllowed(const Object& a, const Object& b, ObjectId ia, ObjectId ib,
                     const QueryFilter& f) const {
        if (!a.enabled || !b.enabled || ia == ib) return false;
        // Parts of one body (same group and owner) are never tested against each other.
        if (a.info.owner != 0 && a.info.owner == b.info.owner && a.info.group == b.info.group)
            return false;
        if (f.group && a.info.group != *f.group && b.info.group != *f.group) return false;
        for (ObjectId x : f.ignore)
            if (x == ia || x == ib) return false;
        const std::uint64_t key = pairKey(ia, ib);
        for (const auto& [x, y] : f.allowPairs)
            if (pairKey(x, y) == key) return false;
        if (!allowedPairs.empty() && allowedPairs.contains(key)) return false;
        if (!allowedGroups.empty() && allowedGroups.contains(groupKey(a.info.group, b.info.group)))
            return false;
        return true;
    }

    DistanceResult signedDistance(ObjectId ia, ObjectId ib) const {
        const Object& a = at(ia);
        const Object& b = at(ib);
        DistanceResult r;
        r.a = ia;
        r.b = ib;
        if (a.core != Core::Convex && b.core != Core::Convex) {
            Eigen::Vector3d a0, a1, b0, b1, ca, cb;
            a.segment(a0, a1);
            b.segment(b0, b1);
            closestSegmentSegment(a0, a1, b0, b1, ca, cb);
            const Eigen::Vector3d d = cb - ca;
            const double len = d.norm();
            Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
            if (len > 1e-12)
                n = d / len;
            else if (b.pose.position != a.pose.position)
                n = (b.pose.position - a.pose.position).normalized();
            r.normal = n;
            r.distance = len - a.rounding - b.rounding;
            r.pointOnA = ca + a.rounding * n;
            r.pointOnB = cb - b.rounding * n;
            return r;
        }
        const btTransform ta = a.co->getWorldTransform();
        const btTransform tb = b.co->getWorldTransform();
        btGjkEpaSolver2::sResults res;
        const btVector3 guess = tb.getOrigin() - ta.getOrigin();
        Eigen::Vector3d pa, pb, n;
        double coreDistance = 0.0;
        if (btGjkEpaSolver2::Distance(a.shape.get(), ta, b.shape.get(), tb, guess, res)) {
            pa = toEigen(res.witnesses[0]);
            pb = toEigen(res.witnesses[1]);
            const Eigen::Vector3d d = pb - pa;
            coreDistance = d.norm();
            n = coreDistance > 1e-12 ? Eigen::Vector3d(d / coreDistance)
                                     : Eigen::Vector3d(ta.getBasis() * -res.normal).normalized();
        } else if (btGjkEpaSolver2::Penetration(a.shape.get(), ta, b.shape.get(), tb, guess, res,
                                                false)) {
            pa = toEigen(res.witnesses[0]);
            pb = toEigen(res.witnesses[1]);
            const Eigen::Vector3d d = pa - pb;
            coreDistance = -d.norm();
            n = d.norm() > 1e-12 ? Eigen::Vector3d(d / d.norm()) : toEigen(res.normal).normalized();
        } else {
            // EPA failed: the cores touch in a degenerate way. Report contact at depth 0 along
            // the centre line.
            pa = a.pose.position;
            pb = b.pose.position;
            const Eigen::Vector3d d = pb - pa;
            n = d.norm() > 1e-12 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitZ();
            coreDistance = 0.0;
        }
        if (!n.allFinite() || n.norm() < 0.5) n = Eigen::Vector3d::UnitZ();
        r.normal = n;
        r.distance = coreDistance - a.rounding - b.rounding;
        r.pointOnA = pa + a.rounding * n;
        r.pointOnB = pb - b.rounding * n;
        return r;
    }

    // A value that is below -tol exactly when the signed distance is: exact except when the
    // rounded cores overlap, where the bound -(rA + rB) already decides and EPA is skipped.
    double collisionValue(ObjectId ia, ObjectId ib, double tol) const {
        const Object& a = at(ia);
        const Object& b = at(ib);
        if (a.core != Core::Convex && b.core != Core::Convex)
            return signedDistance(ia, ib).distance;
        const double rounding = a.rounding + b.rounding;
        btGjkEpaSolver2::sResults res;
        const btTransform& ta = a.co->getWorldTransform();
        const btTransform& tb = b.co->getWorldTransform();
        if (btGjkEpaSolver2::Distance(a.shape.get(), ta, b.shape.get(), tb,
                                      tb.getOrigin() - ta.getOrigin(), res))
            return (res.witnesses[1] - res.witnesses[0]).length() - rounding;
        if (rounding > tol) return -rounding;
        return signedDistance(ia, ib).distance;
    }

    // collisionValue, reused while neither object has moved.
    double cachedDistance(ObjectId ia, ObjectId ib, double tol) const {
        const Object& a = at(ia);
        const Object& b = at(ib);
        const std::uint64_t key = pairKey(ia, ib);
        const bool ordered = static_cast<std::uint32_t>(ia) < static_cast<std::uint32_t>(ib);
        const std::uint64_t va = ordered ? a.version : b.version;
        const std::uint64_t vb = ordered ? b.version : a.version;
        auto it = cache.find(key);
        if (it != cache.end() && it->second.va == va && it->second.vb == vb &&
            it->second.tolerance == tol)
            return it->second.distance;
        const double d = collisionValue(ia, ib, tol);
        cache[key] = {va, vb, tol, d};
        return d;
    }

    static bool aabbOverlap(const btCollisionObject* x, const btCollisionObject* y) {
        const btBroadphaseProxy* p = x->getBroadphaseHandle();
        const btBroadphaseProxy* q = y->getBroadphaseHandle();
        return p->m_aabbMin.x() <= q->m_aabbMax.x() && q->m_aabbMin.x() <= p->m_aabbMax.x() &&
               p->m_aabbMin.y() <= q->m_aabbMax.y() && q->m_aabbMin.y() <= p->m_aabbMax.y() &&
               p->m_aabbMin.z() <= q->m_aabbMax.z() && q->m_aabbMin.z() <= p->m_aabbMax.z();
    }

    void candidates(const Object& o, double margin) const {
        scratch.clear();
        btVector3 lo, hi;
        o.co->getCollisionShape()->getAabb(o.co->getWorldTransform(), lo, hi);
        const btVector3 m(margin, margin, margin);
        AabbCollector cb(&scratch);
        const_cast<btDbvtBroadphase&>(broadphase).aabbTest(lo - m, hi + m, cb);
    }

    // Visits candidate pairs (AABB overlap, filters passed); fn returns false to stop early.
    template <typename Fn> void forEachPair(const QueryFilter& f, Fn&& fn) const {
        if (f.group) {
            std::vector<const btCollisionObject*> found;
            for (std::size_t i = 0; i < objects.size(); ++i) {
                const Object* o = objects[i].get();
                if (!o || !o->enabled || o->info.group != *f.group) continue;
                const ObjectId ia{static_cast<std::uint32_t>(i)};
                candidates(*o, 0.0);
                found.swap(scratch);
                for (const btCollisionObject* co : found) {
                    const ObjectId ib = idOf(co);
                    const Object& b = at(ib);
                    // Pairs inside the group are visited once, from the lower id.
                    if (b.info.group == *f.group &&
                        static_cast<std::uint32_t>(ib) < static_cast<std::uint32_t>(ia))
                        continue;
                    if (!pairAllowed(*o, b, ia, ib, f)) continue;
                    if (!fn(ia, ib)) return;
                }
            }
            return;
        }
        auto& bp = const_cast<btDbvtBroadphase&>(broadphase);
        bp.calculateOverlappingPairs(const_cast<btCollisionDispatcher*>(&dispatcher));
        btBroadphasePairArray& pairs = bp.getOverlappingPairCache()->getOverlappingPairArray();
        for (int i = 0; i < pairs.size(); ++i) {
            const auto* x =
                static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
            const auto* y =
                static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
            if (!aabbOverlap(x, y)) continue;
            ObjectId ia = idOf(x), ib = idOf(y);
            if (static_cast<std::uint32_t>(ia) > static_cast<std::uint32_t>(ib)) std::swap(ia, ib);
            if (!pairAllowed(at(ia), at(ib), ia, ib, f)) continue;
            if (!fn(ia, ib)) return;
        }
    }

    template <typename Fn>
    void forEachPairOf(ObjectId id, double margin, const QueryFilter& f, Fn&& fn) const {
        const Object& o = at(id);
        if (!o.enabled) return;
        std::vector<const btCollisionObject*> found;
        candidates(o, margin);
        found.swap(scratch);
        for (const btCollisionObject* co : found) {
            const ObjectId ib = idOf(co);
            if (!pairAllowed(o, at(ib), id, ib, f)) continue;
            if (!fn(ib)) return;
        }
    }

    Contact toContact(ObjectId ia, ObjectId ib) const {
        if (static_cast<std::uint32_t>(ia) > static_cast<std::uint32_t>(ib)) std::swap(ia, ib);
        const DistanceResult d = signedDistance(ia, ib);
        return {ia, ib, -d.distance, d.pointOnA, d.pointOnB, d.normal};
    }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() {
    if (impl_) clear();
}
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

ObjectId CollisionWorld::add(const geometry::Shape& shape, const geometry::Pose& world_T_object,
                             ObjectInfo info) {
    auto o = std::make_unique<Object>();
    o->geom = shape;
    o->info = std::move(info);
    o->pose = world_T_object;
    o->shape = makeShape(shape, o->core, o->rounding, o->halfLength);
    o->co = std::make_unique<btCollisionObject>();
    o->co->setCollisionShape(o->shape.get());
    o->co->setWorldTransform(toBt(world_T_object));
    const ObjectId id{static_cast<std::uint32_t>(impl_->objects.size())};
    o->co->setUserIndex(static_cast<int>(id));
    o->version = ++impl_->clock;
    impl_->world.addCollisionObject(o->co.get(), btBroadphaseProxy::DefaultFilter,
                                    btBroadphaseProxy::AllFilter);
    impl_->world.updateSingleAabb(o->co.get());
    impl_->objects.push_back(std::move(o));
    ++impl_->live;
    return id;
}

void CollisionWorld::remove(ObjectId id) {
    Object* o = impl_->get(id);
    if (!o) return;
    impl_->world.removeCollisionObject(o->co.get());
    impl_->objects[static_cast<std::size_t>(id)].reset();
    --impl_->live;
}

void CollisionWorld::clear() {
    for (std::size_t i = 0; i < impl_->objects.size(); ++i)
        if (impl_->objects[i]) remove(ObjectId{static_cast<std::uint32_t>(i)});
    impl_->cache.clear();
}

void CollisionWorld::setPose(ObjectId id, const geometry::Pose& world_T_object) {
    Object& o = impl_->at(id);
    o.pose = world_T_object;
    o.co->setWorldTransform(toBt(world_T_object));
    o.version = ++impl_->clock;
    impl_->world.updateSingleAabb(o.co.get());
}

geometry::Pose CollisionWorld::pose(ObjectId id) const {
    return impl_->at(id).pose;
}
void CollisionWorld::setEnabled(ObjectId id, bool enabled) {
    impl_->at(id).enabled = enabled;
}
bool CollisionWorld::enabled(ObjectId id) const {
    return impl_->at(id).enabled;
}
void CollisionWorld::setGroup(ObjectId id, Group group) {
    impl_->at(id).info.group = group;
}
bool CollisionWorld::contains(ObjectId id) const {
    return impl_->get(id) != nullptr;
}
const ObjectInfo& CollisionWorld::info(ObjectId id) const {
    return impl_->at(id).info;
}
const geometry::Shape& CollisionWorld::shape(ObjectId id) const {
    return impl_->at(id).geom;
}
std::size_t CollisionWorld::size() const {
    return impl_->live;
}

geometry::Aabb CollisionWorld::aabb(ObjectId id) const {
    const Object& o = impl_->at(id);
    btVector3 lo, hi;
    o.co->getCollisionShape()->getAabb(o.co->getWorldTransform(), lo, hi);
    return {toEigen(lo), toEigen(hi)};
}

std::vector<ObjectId> CollisionWorld::objects() const {
    std::vector<ObjectId> out;
    for (std::size_t i = 0; i < impl_->objects.size(); ++i)
        if (impl_->objects[i]) out.push_back(ObjectId{static_cast<std::uint32_t>(i)});
    return out;
}

void CollisionWorld::allowCollision(ObjectId a, ObjectId b, bool allowed) {
    if (allowed)
        impl_->allowedPairs.insert(pairKey(a, b));
    else
        impl_->allowedPairs.erase(pairKey(a, b));
}

void CollisionWorld::allowGroupCollision(Group a, Group b, bool allowed) {
    if (allowed)
        impl_->allowedGroups.insert(groupKey(a, b));
    else
        impl_->allowedGroups.erase(groupKey(a, b));
}

bool CollisionWorld::collisionAllowed(ObjectId a, ObjectId b) const {
    const Object* x = impl_->get(a);
    const Object* y = impl_->get(b);
    if (!x || !y) return true;
    if (x->info.owner != 0 && x->info.owner == y->info.owner && x->info.group == y->info.group)
        return true;
    return impl_->allowedPairs.contains(pairKey(a, b)) ||
           impl_->allowedGroups.contains(groupKey(x->info.group, y->info.group));
}

bool CollisionWorld::inCollision(const QueryFilter& filter) const {
    bool hit = false;
    impl_->forEachPair(filter, [&](ObjectId a, ObjectId b) {
        hit = impl_->cachedDistance(a, b, filter.tolerance) < -filter.tolerance;
        return !hit;
    });
    return hit;
}

bool CollisionWorld::inCollision(ObjectId object, const QueryFilter& filter) const {
    bool hit = false;
    impl_->forEachPairOf(object, 0.0, filter, [&](ObjectId b) {
        hit = impl_->cachedDistance(object, b, filter.tolerance) < -filter.tolerance;
        return !hit;
    });
    return hit;
}

namespace {
void sortContacts(std::vector<Contact>& out) {
    std::ranges::sort(out, [](const Contact& x, const Contact& y) {
        return std::pair(static_cast<std::uint32_t>(x.a), static_cast<std::uint32_t>(x.b)) <
               std::pair(static_cast<std::uint32_t>(y.a), static_cast<std::uint32_t>(y.b));
    });
}
} // namespace

std::vector<Contact> CollisionWorld::contacts(const QueryFilter& filter) const {
    std::vector<Contact> out;
    impl_->forEachPair(filter, [&](ObjectId a, ObjectId b) {
        if (impl_->cachedDistance(a, b, filter.tolerance) < -filter.tolerance)
            out.push_back(impl_->toContact(a, b));
        return true;
    });
    sortContacts(out);
    return out;
}

std::vector<Contact> CollisionWorld::contacts(ObjectId object, const QueryFilter& filter) const {
    std::vector<Contact> out;
    impl_->forEachPairOf(object, 0.0, filter, [&](ObjectId b) {
        if (impl_->cachedDistance(object, b, filter.tolerance) < -filter.tolerance)
            out.push_back(impl_->toContact(object, b));
        return true;
    });
    sortContacts(out);
    return out;
}

DistanceResult CollisionWorld::distance(ObjectId a, ObjectId b) const {
    return impl_->signedDistance(a, b);
}

std::vector<DistanceResult> CollisionWorld::distanceToAll(ObjectId object, double margin,
                                                          const QueryFilter& filter) const {
    std::vector<DistanceResult> out;
    impl_->forEachPairOf(object, std::max(0.0, margin), filter, [&](ObjectId b) {
        DistanceResult d = impl_->signedDistance(object, b);
        if (d.distance < margin) out.push_back(d);
        return true;
    });
    std::ranges::sort(out, [](const DistanceResult& x, const DistanceResult& y) {
        return x.distance < y.distance ||
               (x.distance == y.distance &&
                static_cast<std::uint32_t>(x.b) < static_cast<std::uint32_t>(y.b));
    });
    return out;
}

std::optional<DistanceResult> CollisionWorld::nearest(ObjectId object, double margin,
                                                      const QueryFilter& filter) const {
    std::optional<DistanceResult> best;
    impl_->forEachPairOf(object, std::max(0.0, margin), filter, [&](ObjectId b) {
        DistanceResult d = impl_->signedDistance(object, b);
        if (d.distance < margin && (!best || d.distance < best->distance)) best = d;
        return true;
    });
    return best;
}

std::vector<ObjectId> CollisionWorld::queryAabb(const geometry::Aabb& box) const {
    std::vector<ObjectId> out;
    if (box.empty()) return out;
    std::vector<const btCollisionObject*> found;
    AabbCollector cb(&found);
    impl_->broadphase.aabbTest(toBt(box.min), toBt(box.max), cb);
    for (const auto* co : found)
        out.push_back(Impl::idOf(co));
    std::ranges::sort(out, [](ObjectId x, ObjectId y) {
        return static_cast<std::uint32_t>(x) < static_cast<std::uint32_t>(y);
    });
    return out;
}

} // namespace ts::collision
