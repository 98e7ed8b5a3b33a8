// SPDX-License-Identifier: Apache-2.0
#include "world/goal.h"

#include "world/global_poses.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "world/pddl_names.h"
#include "world/support.h"

namespace ts::world {

namespace {

std::string num(double v) {
    if (v == 0.0) return "0";
    char buf[64];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    if (ec != std::errc()) return "0";
    return std::string(buf, ptr);
}

core::Error bad(std::string why) {
    return core::badInput(std::move(why));
}

} // namespace

bool Goal::names(EntityId id) const {
    return std::ranges::find(args, id) != args.end();
}

Goal placementGoal(EntityId item, EntityId owner) {
    return Goal{"attached_to", {item, owner}, std::nullopt};
}

core::Result<Goal> parseGoal(std::string_view text, const Scene& scene) {
    const std::string quoted = "goal '" + std::string(text) + "': ";
    std::vector<std::string> tokens;
    int opens = 0, closes = 0;
    std::string cur;
    auto flush = [&] {
        if (!cur.empty()) tokens.push_back(std::move(cur));
        cur.clear();
    };
    for (char c : text) {
        if (c == '(' || c == ')') {
            flush();
            if (c == '(') {
                if (closes > 0) return core::fail(bad(quoted + "text after the closing ')'"));
                ++opens;
            } else if (++closes > opens) {
                return core::fail(bad(quoted + "unbalanced ')'"));
            }
            if (c == '(' && opens > 1) {
                std::string inner = tokens.size() == 1 ? tokens.front() : std::string();
                for (char& ch : inner)
                    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
                if (inner == "not")
                    return core::fail(
                        bad(quoted + "negated goals are not supported: a goal says where an item "
                                     "must end up, e.g. (attached_to cube1 table-2)"));
                return core::fail(bad(quoted + "a goal is one atom, without nested lists"));
            }
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            flush();
        } else {
            if (opens == 0 || closes > 0)
                return core::fail(bad(quoted + "text outside the parentheses"));
            cur += c;
        }
    }
    flush();
    if (opens == 0)
        return core::fail(
            bad(quoted + "a goal is a PDDL atom such as (attached_to cube1 table-2)"));
    if (closes < opens) return core::fail(bad(quoted + "unbalanced '('"));
    if (tokens.size() < 2)
        return core::fail(bad(quoted + "a goal needs a predicate and at least one entity"));
    Goal g;
    g.predicate = tokens.front();
    for (char& ch : g.predicate)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (pddlSafeName(g.predicate) != g.predicate)
        return core::fail(bad(quoted + "'" + tokens.front() + "' is not a predicate name"));
    std::optional<PddlNames> symbols; // built only when a name is not an entity's own
    for (std::size_t i = 1; i < tokens.size(); ++i) {
        const std::string& name = tokens[i];
        if (name == kRobotSymbol) {
            g.args.push_back(kRobotArg);
            continue;
        }
        if (auto id = scene.idOf(name)) {
            g.args.push_back(*id);
            continue;
        }
        if (!symbols) symbols.emplace(scene);
        auto id = symbols->entity(name);
        if (!id) return core::fail(bad(quoted + "'" + name + "' is not an entity"));
        g.args.push_back(*id);
    }
    return g;
}

std::string argName(EntityId id, const Scene& scene) {
    if (id == kRobotArg) return std::string(kRobotSymbol);
    const Entity* e = scene.find(id);
    if (!e) return "?";
    // A name that would not read back as itself (the arm's "robot", or not one token) is
    // written as its PDDL symbol, which parseGoal resolves to the same entity.
    const bool token = std::ranges::none_of(e->name, [](char c) {
        return c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c));
    });
    if (e->name == kRobotSymbol || !token) return PddlNames(scene).of(id);
    return e->name;
}

std::string goalText(const Goal& goal, const Scene& scene) {
    std::string s = "(" + goal.predicate;
    for (EntityId id : goal.args)
        s += " " + argName(id, scene);
    return s + ")";
}

std::size_t eraseGoalsNaming(std::vector<Goal>& goals, EntityId id) {
    return std::erase_if(goals, [&](const Goal& g) { return g.names(id); });
}

core::Result<geometry::Pose> pinnedPose(const Scene& scene, EntityId itemId, EntityId ownerId,
                                        const GoalPin& pin) {
    if (!std::isfinite(pin.x) || !std::isfinite(pin.y) || !std::isfinite(pin.yaw))
        return core::fail(bad("the pose is not finite"));
    const Entity* item = scene.find(itemId);
    if (!item) return core::fail(bad("the item is not an entity"));
    const Entity* owner = scene.find(ownerId);
    if (!owner) return core::fail(bad("the destination of " + item->name + " is not an entity"));
    const std::string& iname = item->name;
    const std::string& oname = owner->name;
    if (item->shapes.empty()) return core::fail(bad(iname + " has no shape to place"));
    if (item->id == owner->id) return core::fail(bad(iname + " cannot rest on itself"));
    if (scene.isAncestor(item->id, owner->id))
        return core::fail(bad(oname + " rests on " + iname + ": " + iname + " cannot go onto it"));
    const SupportSurface* surface = owner->surface(pin.surface);
    if (!surface) {
        std::string list;
        for (const auto& s : owner->surfaces)
            list += (list.empty() ? "" : ", ") + s.name;
        return core::fail(
            bad(oname + " has no support surface '" + pin.surface + "'" +
                (list.empty() ? std::string(" (it has none)") : " (it has: " + list + ")")));
    }
    const Footprint fp = footprintOf(*item);
    const double c = std::abs(std::cos(pin.yaw)), s = std::abs(std::sin(pin.yaw));
    const double halfX = fp.radius > 0 ? fp.radius : 0.5 * (c * fp.sizeX + s * fp.sizeY);
    const double halfY = fp.radius > 0 ? fp.radius : 0.5 * (s * fp.sizeX + c * fp.sizeY);
    constexpr double kSlack = 1e-6;
    if (std::abs(pin.x) + halfX > 0.5 * surface->sizeX + kSlack ||
        std::abs(pin.y) + halfY > 0.5 * surface->sizeY + kSlack)
        return core::fail(bad(iname + " at (" + num(pin.x) + ", " + num(pin.y) +
                              ") overhangs the edge of " + oname + " (" + pin.surface + ", " +
                              num(surface->sizeX) + " x " + num(surface->sizeY) + " m)"));
    if (surface->clearance > 0 && fp.height > surface->clearance)
        return core::fail(bad(iname + " (" + num(fp.height) + " m tall) does not fit below the " +
                              num(surface->clearance) + " m above " + oname + " (" + pin.surface +
                              ")"));
    const auto world_T_surface = scene.surfacePose(owner->id, pin.surface);
    if (!world_T_surface) return core::fail(bad(oname + " has no pose"));
    const geometry::Pose world_T_item =
        *world_T_surface * geometry::Pose::fromXyzYaw(pin.x, pin.y, restingOffset(*item), pin.yaw);
    // Bounding boxes at the pin, shrunk a little so resting on the top face is not a touch.
    std::vector<geometry::Aabb> boxes;
    for (const auto& sh : item->shapes)
        boxes.push_back(
            geometry::shapeAabb(sh.shape, world_T_item * sh.entity_T_shape).inflated(-2e-3));
    std::string blocker;
    const GlobalPoses poses(scene);
    scene.forEach([&](const Entity& e) {
        if (!blocker.empty() || e.id == item->id || poses.isAncestor(item->id, e.id)) return;
        if (e.kind == EntityKind::Frame) return;
        if (e.kind == EntityKind::Item && e.graspable) return; // the planner moves it
        const geometry::Pose& world_T_e = poses(e.id);
        for (const auto& sh : e.shapes) {
            const geometry::Aabb b = geometry::shapeAabb(sh.shape, world_T_e * sh.entity_T_shape);
            for (const auto& box : boxes)
                if (box.intersects(b)) {
                    blocker = e.name;
                    return;
                }
        }
    });
    if (!blocker.empty())
        return core::fail(
            bad(iname + " there would be inside " + blocker + ", which the robot cannot move"));
    return world_T_item;
}

std::optional<std::string> overlappingPins(const Scene& scene, const std::vector<Goal>& goals) {
    // The items' shape bounds at their pins, shrunk a little so neighbours may touch.
    std::vector<std::pair<const Goal*, std::vector<geometry::Aabb>>> boxes;
    for (const Goal& g : goals) {
        if (!g.pin || !g.isPlacement()) continue;
        const Entity* item = scene.find(g.item());
        auto pose = pinnedPose(scene, g.item(), g.owner(), *g.pin);
        std::vector<geometry::Aabb> b;
        if (item && pose)
            for (const auto& sh : item->shapes)
                b.push_back(
                    geometry::shapeAabb(sh.shape, *pose * sh.entity_T_shape).inflated(-2e-3));
        boxes.emplace_back(&g, std::move(b));
    }
    for (std::size_t j = 1; j < boxes.size(); ++j)
        for (std::size_t i = 0; i < j; ++i)
            for (const auto& a : boxes[i].second)
                for (const auto& b : boxes[j].second)
                    if (a.intersects(b))
                        return "the pinned placements of " +
                               argName(boxes[i].first->item(), scene) + " and " +
                               argName(boxes[j].first->item(), scene) +
                               " overlap: both cannot stand there";
    return std::nullopt;
}

} // namespace ts::world
