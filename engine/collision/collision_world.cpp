// SPDX-License-Identifier: Apache-2.0
#include "collision/collision_world.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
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
    // Oriented bounding box in the object frame (exact for boxes): the boolean and margin
    // queries reject most pairs with a separating-axis test on these before any GJK.
    Eigen::Vector3d boxCentre = Eigen::Vector3d::Zero();
    Eigen::Vector3d boxHalf = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    bool isBox = false;
    bool orientationStale = false; // pose.orientation lags `rotation` (set from a matrix)

    void segment(Eigen::Vector3d& a, Eigen::Vector3d& b) const {
        const Eigen::Vector3d axis = rotation.col(2) * halfLength;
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
        hull->setMargin(0.0); // before recalcLocalAabb, which caches the AABB with the margin
        if (m->data && !m->data->vertices.empty()) {
            // The exact hull's vertices, so GJK's support loop runs over few points.
            std::vector<double> coords;
            coords.reserve(3 * m->data->vertices.size());
            for (const auto& v : m->data->vertices)
                coords.insert(coords.end(), {v.x(), v.y(), v.z()});
            btConvexHullComputer computer;
            computer.compute(coords.data(), 3 * sizeof(double),
                             static_cast<int>(m->data->vertices.size()), 0.0, 0.0);
            if (computer.vertices.size() >= 4 &&
                computer.original_vertex_index.size() == computer.vertices.size()) {
                // The input points the hull picked, not its computed coordinates: the computer
                // works on a quantised copy and can return 0.39998 for an input of 0.4.
                const auto& input = m->data->vertices;
                for (int i = 0; i < computer.vertices.size(); ++i) {
                    const auto k = std::size_t(computer.original_vertex_index[i]);
                    hull->addPoint(k < input.size() ? toBt(input[k]) : computer.vertices[i], false);
                }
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

// Separating-axis test between two oriented boxes (centre c, rotation R, half extents h).
// Returns the smallest overlap of their projections over the 15 candidate axes (normalised):
// <= 0 means separated, and for two boxes it is exactly the penetration depth. Stops as
// soon as an axis gives an overlap below `stopBelow`.
double boxOverlap(const Eigen::Vector3d& ca, const Eigen::Matrix3d& ra, const Eigen::Vector3d& ha,
                  const Eigen::Vector3d& cb, const Eigen::Matrix3d& rb, const Eigen::Vector3d& hb,
                  double stopBelow) {
    // B's axes in A's frame and the centre offset in A's frame.
    const Eigen::Matrix3d r = ra.transpose() * rb;
    const Eigen::Vector3d t = ra.transpose() * (cb - ca);
    Eigen::Matrix3d absR;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            absR(i, j) = std::abs(r(i, j)) + 1e-12;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
        const double o = ha[i] + hb.dot(absR.row(i)) - std::abs(t[i]);
        best = std::min(best, o);
        if (best < stopBelow) return best;
    }
    for (int j = 0; j < 3; ++j) {
        const double o = ha.dot(absR.col(j)) + hb[j] - std::abs(t.dot(r.col(j)));
        best = std::min(best, o);
        if (best < stopBelow) return best;
    }
    for (int i = 0; i < 3; ++i) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; ++j) {
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            // Axis e_i x (R e_j) in A's frame: its components are (0, -r(i2,j), r(i1,j))
            // rotated into place; its length is sqrt(1 - r(i,j)^2).
            const double len2 = 1.0 - r(i, j) * r(i, j);
            if (len2 < 1e-10) continue; // parallel edges: covered by the face axes
            const double len = std::sqrt(len2);
            const double ra_ = ha[i1] * absR(i2, j) + ha[i2] * absR(i1, j);
            const double rb_ = hb[j1] * absR(i, j2) + hb[j2] * absR(i, j1);
            const double d = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
            const double o = (ra_ + rb_ - d) / len;
            best = std::min(best, o);
            if (best < stopBelow) return best;
        }
    }
    return best;
}

// Signed distance between a point and a box (centre c, rotation R, half extents h), with
// the closest point on the box surface.
double pointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& c,
                        const Eigen::Matrix3d& rot, const Eigen::Vector3d& h,
                        Eigen::Vector3d& onBox, Eigen::Vector3d& normal) {
    const Eigen::Vector3d local = rot.transpose() * (p - c);
    const Eigen::Vector3d clamped = local.cwiseMax(-h).cwiseMin(h);
    const Eigen::Vector3d d = local - clamped;
    const double outside = d.norm();
    if (outside > 0) {
        onBox = c + rot * clamped;
        normal = rot * (d / outside); // from the box towards the point
        return outside;
    }
    // Inside: the nearest face.
    int axis = 0;
    double depth = std::numeric_limits<double>::infinity();
    double sign = 1;
    for (int i = 0; i < 3; ++i) {
        const double di = h[i] - std::abs(local[i]);
        if (di < depth) {
            depth = di;
            axis = i;
            sign = local[i] >= 0 ? 1.0 : -1.0;
        }
    }
    Eigen::Vector3d face = local;
    face[axis] = sign * h[axis];
    onBox = c + rot * face;
    normal = rot.col(axis) * sign;
    return -depth;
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
    // Moving an object only updates its tree leaf: the queries below look up candidates
    // themselves, so Bullet's pair cache is filled only when a world-wide query asks for it.
    Impl() { broadphase.m_deferedcollide = true; }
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
    mutable std::vector<const btCollisionObject*> scratchOuter;
    mutable std::vector<const btCollisionObject*> scratchOthers;
    // The pair that made the last inCollision() true: consecutive queries (a motion
    // checked state by state) usually fail on it again, so it is tried first.
    mutable std::pair<ObjectId, ObjectId> lastHit{kNoObject, kNoObject};
    // Bumped whenever the objects, their groups/enabled flags or the ACM change.
    std::uint64_t structure = 0;
    // A group's enabled members and the pairs among them the ACM leaves checked, valid while
    // `structure` is unchanged.
    struct GroupCache {
        std::optional<Group> group;
        std::uint64_t structure = ~0ull;
        std::vector<const btCollisionObject*> members;
        std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>> pairs;
    };
    mutable GroupCache groupCache;

    const GroupCache& groupMembers(Group g) const {
        GroupCache& c = groupCache;
        if (c.group == g && c.structure == structure) return c;
        c.group = g;
        c.structure = structure;
        c.members.clear();
        c.pairs.clear();
        for (const auto& o : objects)
            if (o && o->enabled && o->info.group == g) c.members.push_back(o->co.get());
        const QueryFilter none;
        for (std::size_t i = 0; i < c.members.size(); ++i)
            for (std::size_t j = i + 1; j < c.members.size(); ++j) {
                const ObjectId ia = idOf(c.members[i]), ib = idOf(c.members[j]);
                if (pairAllowed(at(ia), at(ib), ia, ib, none))
                    c.pairs.emplace_back(c.members[i], c.members[j]);
            }
        return c;
    }

    // The per-query parts of pairAllowed (the rest is in the group cache).
    static bool queryAllows(ObjectId ia, ObjectId ib, const QueryFilter& f) {
        for (ObjectId x : f.ignore)
            if (x == ia || x == ib) return false;
        if (!f.allowPairs.empty()) {
            const std::uint64_t key = pairKey(ia, ib);
            for (const auto& [x, y] : f.allowPairs)
                if (pairKey(x, y) == key) return false;
        }
        return true;
    }

    // The exact AABB (btCollisionWorld::updateSingleAabb would add Bullet's 2 cm contact
    // threshold).
    void updateAabb(btCollisionObject& co) {
        btVector3 lo, hi;
        co.getCollisionShape()->getAabb(co.getWorldTransform(), lo, hi);
        broadphase.setAabb(co.getBroadphaseHandle(), lo, hi, &dispatcher);
    }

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

    // Overlap of the two objects' bounding boxes along their best separating axis: an upper
    // bound on the penetration depth and, negated, a lower bound on the distance.
    static double boundsOverlap(const Object& a, const Object& b, double stopBelow) {
        return boxOverlap(a.pose.position + a.rotation * a.boxCentre, a.rotation, a.boxHalf,
                          b.pose.position + b.rotation * b.boxCentre, b.rotation, b.boxHalf,
                          stopBelow);
    }

    // Boolean narrowphase: true exactly when the signed distance is below -tol. Bounding-box
    // rejection first, closed forms for box-box, sphere-box and sphere/capsule pairs, GJK on
    // the cores (EPA skipped) for the rest.
    bool penetrates(ObjectId ia, ObjectId ib, double tol) const {
        const Object& a = at(ia);
        const Object& b = at(ib);
        const double overlap = boundsOverlap(a, b, tol);
        if (overlap <= tol) return false;
        if (a.isBox && b.isBox) return true; // the overlap is the exact depth
        if (a.core != Core::Convex && b.core != Core::Convex)
            return signedDistance(ia, ib).distance < -tol;
        const Object* box = a.isBox ? &a : b.isBox ? &b : nullptr;
        const Object* ball = a.core == Core::Point ? &a : b.core == Core::Point ? &b : nullptr;
        if (box && ball) {
            Eigen::Vector3d on, n;
            return pointBoxDistance(ball->pose.position, box->pose.position, box->rotation,
                                    box->boxHalf, on, n) -
                       ball->rounding <
                   -tol;
        }
        return collisionValue(ia, ib, tol) < -tol;
    }

    // penetrates(), reused while neither object has moved.
    bool cachedPenetrates(ObjectId ia, ObjectId ib, double tol) const {
        const Object& a = at(ia);
        const Object& b = at(ib);
        const std::uint64_t key = pairKey(ia, ib);
        const bool ordered = static_cast<std::uint32_t>(ia) < static_cast<std::uint32_t>(ib);
        const std::uint64_t va = ordered ? a.version : b.version;
        const std::uint64_t vb = ordered ? b.version : a.version;
        auto it = cache.find(key);
        if (it != cache.end() && it->second.va == va && it->second.vb == vb &&
            it->second.tolerance == tol)
            return it->second.distance < 0;
        const bool hit = penetrates(ia, ib, tol);
        if (it != cache.end())
            it->second = {va, vb, tol, hit ? -1.0 : 1.0};
        else
            cache.emplace(key, Cached{va, vb, tol, hit ? -1.0 : 1.0});
        return hit;
    }

    // Signed distance when it is below `margin` (nullopt otherwise, often without GJK).
    std::optional<DistanceResult> distanceBelow(ObjectId ia, ObjectId ib, double margin) const {
        const Object& a = at(ia);
        const Object& b = at(ib);
        if (-boundsOverlap(a, b, -margin) >= margin) return std::nullopt;
        DistanceResult d;
        const bool aBox = a.isBox && b.core == Core::Point;
        const bool bBox = b.isBox && a.core == Core::Point;
        if (aBox || bBox) {
            const Object& box = aBox ? a : b;
            const Object& ball = aBox ? b : a;
            Eigen::Vector3d on, n;
            const double sd = pointBoxDistance(ball.pose.position, box.pose.position, box.rotation,
                                               box.boxHalf, on, n) -
                              ball.rounding;
            d.a = ia;
            d.b = ib;
            d.distance = sd;
            const Eigen::Vector3d onBall = ball.pose.position - ball.rounding * n;
            // n points from the box towards the ball.
            d.normal = aBox ? n : Eigen::Vector3d(-n);
            d.pointOnA = aBox ? on : onBall;
            d.pointOnB = aBox ? onBall : on;
        } else {
            d = signedDistance(ia, ib);
        }
        if (d.distance < margin) return d;
        return std::nullopt;
    }

    // The proxies hold the tight AABBs (the tree's leaves are enlarged).
    static bool aabbOverlap(const btCollisionObject* x, const btCollisionObject* y,
                            double margin = 0.0) {
        const btBroadphaseProxy* p = x->getBroadphaseHandle();
        const btBroadphaseProxy* q = y->getBroadphaseHandle();
        return p->m_aabbMin.x() <= q->m_aabbMax.x() + margin &&
               q->m_aabbMin.x() <= p->m_aabbMax.x() + margin &&
               p->m_aabbMin.y() <= q->m_aabbMax.y() + margin &&
               q->m_aabbMin.y() <= p->m_aabbMax.y() + margin &&
               p->m_aabbMin.z() <= q->m_aabbMax.z() + margin &&
               q->m_aabbMin.z() <= p->m_aabbMax.z() + margin;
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
            // One tree query with the AABB around the whole group (the robot), then the
            // members against each other and against what that query found.
            const GroupCache& group = groupMembers(*f.group);
            const std::vector<const btCollisionObject*>& members = group.members;
            if (members.empty()) return;
            btVector3 lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
            btVector3 hi = -lo;
            for (const btCollisionObject* co : members) {
                const btBroadphaseProxy* p = co->getBroadphaseHandle();
                lo.setMin(p->m_aabbMin);
                hi.setMax(p->m_aabbMax);
            }
            scratch.clear();
            AabbCollector cb(&scratch);
            const_cast<btDbvtBroadphase&>(broadphase).aabbTest(lo, hi, cb);
            std::vector<const btCollisionObject*>& others = scratchOthers;
            others.clear();
            for (const btCollisionObject* co : scratch)
                if (at(idOf(co)).info.group != *f.group) others.push_back(co);
            for (const auto& [x, y] : group.pairs) {
                if (!aabbOverlap(x, y)) continue;
                const ObjectId ia = idOf(x), ib = idOf(y);
                if (!queryAllows(ia, ib, f)) continue;
                if (!fn(ia, ib)) return;
            }
            for (std::size_t i = 0; i < members.size(); ++i) {
                const btCollisionObject* x = members[i];
                const ObjectId ia = idOf(x);
                const Object& a = at(ia);
                for (const btCollisionObject* y : others) {
                    if (!aabbOverlap(x, y)) continue;
                    const ObjectId ib = idOf(y);
                    if (!pairAllowed(a, at(ib), ia, ib, f)) continue;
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
        std::vector<const btCollisionObject*>& found = scratchOuter;
        candidates(o, margin);
        found.swap(scratch);
        for (const btCollisionObject* co : found) {
            if (!aabbOverlap(o.co.get(), co, margin)) continue;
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
    o->isBox = std::holds_alternative<geometry::Box>(shape);
    {
        btVector3 lo, hi;
        btTransform identity;
        identity.setIdentity();
        o->shape->getAabb(identity, lo, hi);
        o->boxCentre = 0.5 * (toEigen(lo) + toEigen(hi));
        o->boxHalf = 0.5 * (toEigen(hi) - toEigen(lo));
    }
    o->rotation = world_T_object.orientation.toRotationMatrix();
    o->co = std::make_unique<btCollisionObject>();
    o->co->setCollisionShape(o->shape.get());
    o->co->setWorldTransform(toBt(world_T_object));
    const ObjectId id{static_cast<std::uint32_t>(impl_->objects.size())};
    o->co->setUserIndex(static_cast<int>(id));
    o->version = ++impl_->clock;
    impl_->world.addCollisionObject(o->co.get(), btBroadphaseProxy::DefaultFilter,
                                    btBroadphaseProxy::AllFilter);
    impl_->updateAabb(*o->co);
    impl_->objects.push_back(std::move(o));
    ++impl_->live;
    ++impl_->structure;
    // Bullet's dynamic tree inserts each leaf next to its nearest neighbour and never
    // rebalances on its own: objects added in spatial order (a stack of 5,000 boxes) make it a
    // list, and every insert and query O(n). Rebuilding it top-down whenever the count doubles
    // keeps it balanced at O(log n) amortised per insert.
    if (impl_->live >= 256 && (impl_->live & (impl_->live - 1)) == 0) impl_->broadphase.optimize();
    return id;
}

void CollisionWorld::remove(ObjectId id) {
    Object* o = impl_->get(id);
    if (!o) return;
    impl_->world.removeCollisionObject(o->co.get());
    impl_->objects[static_cast<std::size_t>(id)].reset();
    --impl_->live;
    ++impl_->structure;
}

void CollisionWorld::clear() {
    for (std::size_t i = 0; i < impl_->objects.size(); ++i)
        if (impl_->objects[i]) remove(ObjectId{static_cast<std::uint32_t>(i)});
    impl_->cache.clear();
}

void CollisionWorld::setPose(ObjectId id, const geometry::Pose& world_T_object) {
    Object& o = impl_->at(id);
    o.pose = world_T_object;
    o.orientationStale = false;
    o.rotation = world_T_object.orientation.toRotationMatrix();
    o.co->setWorldTransform(toBt(world_T_object));
    o.version = ++impl_->clock;
    impl_->updateAabb(*o.co);
}

void CollisionWorld::setPose(ObjectId id, const Eigen::Isometry3d& world_T_object) {
    Object& o = impl_->at(id);
    o.pose.position = world_T_object.translation();
    o.rotation = world_T_object.linear();
    o.orientationStale = true;
    const Eigen::Matrix3d& r = o.rotation;
    btTransform& t = o.co->getWorldTransform();
    t.setBasis(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                           r(2, 2)));
    t.setOrigin(toBt(o.pose.position));
    o.version = ++impl_->clock;
    impl_->updateAabb(*o.co);
}

geometry::Pose CollisionWorld::pose(ObjectId id) const {
    Object& o = impl_->at(id);
    if (o.orientationStale) {
        o.pose.orientation = Eigen::Quaterniond(o.rotation).normalized();
        o.orientationStale = false;
    }
    return o.pose;
}
void CollisionWorld::setEnabled(ObjectId id, bool enabled) {
    impl_->at(id).enabled = enabled;
    ++impl_->structure;
}
bool CollisionWorld::enabled(ObjectId id) const {
    return impl_->at(id).enabled;
}
void CollisionWorld::setGroup(ObjectId id, Group group) {
    impl_->at(id).info.group = group;
    ++impl_->structure;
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
    ++impl_->structure;
    if (allowed)
        impl_->allowedPairs.insert(pairKey(a, b));
    else
        impl_->allowedPairs.erase(pairKey(a, b));
}

void CollisionWorld::allowGroupCollision(Group a, Group b, bool allowed) {
    ++impl_->structure;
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
    Impl& m = *impl_;
    if (const auto [a, b] = m.lastHit; m.get(a) && m.get(b)) {
        const Object& x = m.at(a);
        const Object& y = m.at(b);
        const bool inGroup =
            !filter.group || x.info.group == *filter.group || y.info.group == *filter.group;
        if (inGroup && Impl::aabbOverlap(x.co.get(), y.co.get()) &&
            m.pairAllowed(x, y, a, b, filter) && m.cachedPenetrates(a, b, filter.tolerance))
            return true;
    }
    bool hit = false;
    m.forEachPair(filter, [&](ObjectId a, ObjectId b) {
        hit = m.cachedPenetrates(a, b, filter.tolerance);
        if (hit) m.lastHit = {a, b};
        return !hit;
    });
    return hit;
}

bool CollisionWorld::inCollision(ObjectId object, const QueryFilter& filter) const {
    bool hit = false;
    impl_->forEachPairOf(object, 0.0, filter, [&](ObjectId b) {
        hit = impl_->cachedPenetrates(object, b, filter.tolerance);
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
        if (impl_->cachedPenetrates(a, b, filter.tolerance)) out.push_back(impl_->toContact(a, b));
        return true;
    });
    sortContacts(out);
    return out;
}

std::vector<Contact> CollisionWorld::contacts(ObjectId object, const QueryFilter& filter) const {
    std::vector<Contact> out;
    impl_->forEachPairOf(object, 0.0, filter, [&](ObjectId b) {
        if (impl_->cachedPenetrates(object, b, filter.tolerance))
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
        if (auto d = impl_->distanceBelow(object, b, margin)) out.push_back(*d);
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
        const auto d = impl_->distanceBelow(object, b, margin);
        if (d && (!best || d->distance < best->distance)) best = d;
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
