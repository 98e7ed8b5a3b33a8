// SPDX-License-Identifier: Apache-2.0
#include "exports.h"

#include <filesystem>
#include <memory>

#include "core/text_file.h"
#include "planning.h"
#include "tamp/loop.h"
#ifdef TS_TAMP_HAVE_GEOMETRY
#include "tamp/geometric_backend.h"
#endif
#include "tamp/symbolic_state.h"
#include "tamp/task_planner.h"

namespace ts::widgets {

namespace {

/// The loop's view of the world when no geometric backend is built in: one ItemInfo per
/// entity with shapes, referenced by its parent.
tamp::WorldSnapshot snapshotOf(const world::WorldDocument& world) {
    tamp::WorldSnapshot snap;
    const world::Scene& scene = world.scene;
    scene.forEach([&](const world::Entity& e) {
        if (e.kind == world::EntityKind::Frame || e.shapes.empty()) return;
        tamp::ItemInfo info;
        info.name = tamp::pddlName(e.name);
        if (const auto* p = scene.find(e.parent)) info.reference = tamp::pddlName(p->name);
        info.graspable = e.graspable && e.kind == world::EntityKind::Item;
        info.support = !e.surfaces.empty();
        const geometry::Aabb b = scene.worldAabb(e.id);
        const Eigen::Vector3d c = b.centre(), s = b.size();
        info.position = {c.x(), c.y(), c.z()};
        info.yaw = scene.globalPose(e.id).yaw();
        info.size = {s.x(), s.y(), s.z()};
        snap.items.push_back(info);
    });
    snap.base = {world.robot.x, world.robot.y, world.robot.yaw};
    return snap;
}

} // namespace

core::Result<PddlPair> currentStatePddl(const world::WorldDocument& world,
                                        const std::string& problemName) {
    auto domain = tamp::loadTiagoDomain();
    if (!domain) return core::fail(domain.error());
    auto goal = tamp::parseGoal(world.goals);
    if (!goal) return core::fail(goal.error());
    tamp::WorldSnapshot snap;
    std::unique_ptr<tamp::Backend> backend;
    if (geometricBackendAvailable()) {
        auto made = defaultBackendFactory()(world);
        if (!made) return core::fail(made.error());
        backend = std::move(*made);
        snap = backend->snapshot();
    } else {
        snap = snapshotOf(world);
    }
    auto state = tamp::buildSymbolicState(snap);
    if (!state) return core::fail(state.error());
    if (auto st = state->validateGoal(*goal); !st) return core::fail(st.error());
#ifdef TS_TAMP_HAVE_GEOMETRY
    // Pinned goals as the loop adds them: a position object and its (obj_at item P) goal.
    if (backend) {
        auto pins = tamp::addPinnedPositions(*state, snap, tamp::pinnedGoals(world, *goal),
                                             *backend, *goal);
        if (!pins) return core::fail(pins.error());
        for (const auto& p : *pins)
            goal->push_back({"obj_at", {p.item, p.position}});
    }
#endif
    return PddlPair{*domain, state->problemText(*goal, problemName)};
}

core::Result<PddlPair> iterationPddl(const tamp::ExecutionRecord& record, int index) {
    if (index < 0 || index >= int(record.iterations.size()))
        return core::fail(
            core::badInput("no iteration " + std::to_string(index + 1) + " in the record"));
    return PddlPair{record.domainText, record.iterations[std::size_t(index)].problemText};
}

core::Result<std::string> writePddl(const PddlPair& pddl, const std::string& problemPath) {
    const std::filesystem::path p(problemPath);
    const std::string domainPath =
        (p.parent_path() / (p.stem().string() + "-domain.pddl")).string();
    if (auto st = core::writeFileAtomic(domainPath, pddl.domain); !st)
        return core::fail(st.error());
    if (auto st = core::writeFileAtomic(problemPath, pddl.problem); !st)
        return core::fail(st.error());
    return domainPath;
}

core::Status writePlan(const tamp::ExecutionRecord& record, const std::string& path) {
    return core::writeFileAtomic(path, tamp::planText(record.executedPlan));
}

} // namespace ts::widgets
