// SPDX-License-Identifier: Apache-2.0
#include "exports.h"

#include <filesystem>

#include "core/text_file.h"
#include "planning.h"
#include "tamp/loop.h"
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
    if (geometricBackendAvailable()) {
        auto backend = defaultBackendFactory()(world);
        if (!backend) return core::fail(backend.error());
        snap = (*backend)->snapshot();
    } else {
        snap = snapshotOf(world);
    }
    auto state = tamp::buildSymbolicState(snap);
    if (!state) return core::fail(state.error());
    if (auto st = state->validateGoal(*goal); !st) return core::fail(st.error());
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
