// SPDX-License-Identifier: Apache-2.0
// `tamp check WORLD`: load a world file and report its entities, support surfaces, goals,
// initial collisions and floating items. Exit 0 when clean, 1 with the errors otherwise.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli.h"
#include "collision/scene_collision.h"
#include "geometry/shape.h"
#include "robot_args.h"
#include "world/global_poses.h"
#include "world/grid_map.h"
#include "world/pddl_names.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::cli {
namespace {

std::string describeShapes(const world::Entity& e) {
    if (e.furniture == world::FurnitureType::Table)
        return "table " + std::to_string(e.table.width).substr(0, 5) + " x " +
               std::to_string(e.table.depth).substr(0, 5) + " x " +
               std::to_string(e.table.height).substr(0, 5) + " m";
    if (e.furniture == world::FurnitureType::Shelf)
        return "shelf, " + std::to_string(e.shelf.boards) + " boards";
    if (e.shapes.empty()) return "frame";
    if (e.shapes.size() > 1) return std::to_string(e.shapes.size()) + " shapes";
    char buf[128];
    const auto& s = e.shapes.front().shape;
    if (const auto* b = std::get_if<geometry::Box>(&s))
        std::snprintf(buf, sizeof buf, "box %.3g x %.3g x %.3g m", b->size.x(), b->size.y(),
                      b->size.z());
    else if (const auto* c = std::get_if<geometry::Cylinder>(&s))
        std::snprintf(buf, sizeof buf, "cylinder r %.3g h %.3g m", c->radius, c->height);
    else if (const auto* sp = std::get_if<geometry::Sphere>(&s))
        std::snprintf(buf, sizeof buf, "sphere r %.3g m", sp->radius);
    else if (const auto* cap = std::get_if<geometry::Capsule>(&s))
        std::snprintf(buf, sizeof buf, "capsule r %.3g l %.3g m", cap->radius, cap->length);
    else if (const auto* m = std::get_if<geometry::Mesh>(&s))
        std::snprintf(buf, sizeof buf, "mesh %s (%zu triangles, convex hull)", m->source.c_str(),
                      m->data ? m->data->triangles.size() : std::size_t{0});
    else
        buf[0] = '\0';
    return buf;
}

int run(const ParsedArgs& args) {
    const std::string path = args.positional.at(0);
    const world::LoadReport report = world::loadWorldReport(path);
    for (const auto& w : report.warnings)
        std::fprintf(stderr, "%s\n", w.format().c_str());
    if (!report.document) {
        // One error (e.g. a missing file) is one line; several get a summary line too.
        if (report.errors.size() == 1) {
            std::fprintf(stderr, "tamp check: %s\n", report.errors.front().format().c_str());
        } else {
            for (const auto& e : report.errors)
                std::fprintf(stderr, "%s\n", e.format().c_str());
            std::fprintf(stderr, "tamp check: %zu errors in %s\n", report.errors.size(),
                         path.c_str());
        }
        return report.errors.empty() ? int(kExitInternal) : exitCodeFor(report.errors.front().code);
    }
    const world::WorldDocument& doc = *report.document;
    const world::Scene& scene = doc.scene;
    std::printf("world %s%s%s: %zu entities\n", path.c_str(), doc.name.empty() ? "" : " — ",
                doc.name.c_str(), scene.size());
    std::printf("robot start: x %.3f  y %.3f  yaw %.3f rad\n", doc.robot.x, doc.robot.y,
                doc.robot.yaw);
    // The robot: the world's <robot urdf> (or --robot), else the bundled TIAGo.
    int robotProblems = 0;
    {
        const core::LogSink notes(
            [](core::LogLevel level, std::string_view m) {
                std::fprintf(stderr, "%s: %.*s\n", core::toString(level), int(m.size()), m.data());
            },
            core::LogLevel::Info);
        const world::RobotDescription& rd = doc.robotDescription;
        auto model = robotFor(args, &doc, notes);
        if (!model) {
            std::fprintf(stderr, "%s: error: robot: %s\n", path.c_str(),
                         model.error().format().c_str());
            ++robotProblems;
        } else {
            const std::string from = args.value("robot") ? *args.value("robot")
                                     : rd.empty()        ? std::string("the bundled TIAGo")
                                                         : rd.path(rd.urdf);
            std::printf("robot: %s from %s, %d configuration entries, %d links\n",
                        (*model)->name().c_str(), from.c_str(), (*model)->nq(),
                        (*model)->linkCount());
        }
    }
    std::printf("planner: seed %llu, %s, time budget %.0f s, top grasps %s, side grasps %s\n",
                static_cast<unsigned long long>(doc.planner.seed),
                doc.planner.optimal ? "optimal" : "satisficing", doc.planner.timeBudget,
                doc.planner.topGraspAllowed ? "on" : "off",
                doc.planner.sideGraspAllowed ? "on" : "off");

    std::printf("\nentities:\n");
    const world::GlobalPoses poses(scene); // one pass: a 5,000-deep stack stays linear
    scene.forEach([&](const world::Entity& e) {
        const geometry::Pose& g = poses(e.id);
        std::string parent = "world";
        if (e.parent != world::kWorld) {
            parent = scene.find(e.parent)->name;
            if (!e.parentSurface.empty()) parent += "/" + e.parentSurface;
        }
        std::printf("  %-22s %-9s %-34s on %-22s at (%.3f, %.3f, %.3f) yaw %.2f%s\n",
                    e.name.c_str(), world::toString(e.kind), describeShapes(e).c_str(),
                    parent.c_str(), g.position.x(), g.position.y(), g.position.z(), g.yaw(),
                    e.graspable ? "  graspable" : "");
    });

    std::printf("\nsupport surfaces:\n");
    for (const auto& ref : world::allSurfaces(scene)) {
        const world::SupportSurface* s = scene.find(ref.owner)->surface(ref.surface);
        const geometry::Pose p = *poses.surface(ref.owner, ref.surface);
        std::printf("  %-30s %.3f x %.3f m at height %.3f%s\n",
                    (scene.find(ref.owner)->name + "/" + ref.surface).c_str(), s->sizeX, s->sizeY,
                    p.position.z(),
                    s->clearance > 0.0
                        ? (", " + std::to_string(s->clearance).substr(0, 5) + " m clear").c_str()
                        : "");
    }

    std::printf("\ngoals:\n");
    if (doc.goals.empty()) std::printf("  (none)\n");
    const world::PddlNames symbols(scene);
    for (const auto& g : doc.goals) {
        std::string pddl = "(" + g.predicate;
        for (world::EntityId id : g.args)
            pddl += " " + symbols.of(id);
        pddl += ")";
        const std::string text = world::goalText(g, scene);
        std::printf("  %s%s%s\n", text.c_str(), pddl == text ? "" : "  planned as ",
                    pddl == text ? "" : pddl.c_str());
    }

    int problems = robotProblems;
    collision::CollisionWorld cw;
    collision::SceneCollision sc(scene, cw);
    const auto contacts = sc.entityContacts();
    std::printf("\ninitial collisions: %s\n", contacts.empty() ? "none" : "");
    for (const auto& c : contacts) {
        std::fprintf(stderr, "%s: error: '%s' collides with '%s' (%.1f mm deep)\n", path.c_str(),
                     scene.find(c.a)->name.c_str(), scene.find(c.b)->name.c_str(),
                     1000.0 * c.depth);
        ++problems;
    }
    const auto floating = world::floatingItems(scene);
    std::printf("floating items: %s\n", floating.empty() ? "none" : "");
    for (const auto& f : floating) {
        std::fprintf(stderr, "%s: error: '%s' floats %.1f mm above the nearest surface below it\n",
                     path.c_str(), f.name.c_str(), 1000.0 * f.gap);
        ++problems;
    }
    world::GridMapOptions opt;
    opt.include = {Eigen::Vector2d(doc.robot.x, doc.robot.y)};
    const world::GridMap map = world::buildGridMap(scene, opt);
    const bool onMap = world::insideMap(map.dilated, doc.robot.x, doc.robot.y);
    const bool startFree = onMap && world::isFree(map.dilated, doc.robot.x, doc.robot.y);
    std::printf("robot start on the grid map (%.2f m cells, %.2f m footprint): %s\n",
                opt.resolution, opt.robotRadius,
                startFree ? "free" : (onMap ? "blocked" : "outside the map"));
    if (!onMap) {
        const auto& g = map.dilated;
        std::fprintf(stderr,
                     "%s: error: the robot's start pose (%g, %g) is outside the map, which "
                     "covers x %.2f to %.2f and y %.2f to %.2f m (at most %d cells of %.2f m "
                     "per side around the furniture)\n",
                     path.c_str(), doc.robot.x, doc.robot.y, g.originX,
                     g.originX + g.width * g.resolution, g.originY,
                     g.originY + g.height * g.resolution, world::kMaxGridCellsPerSide,
                     g.resolution);
        ++problems;
    } else if (!startFree) {
        std::fprintf(stderr, "%s: error: the robot's start pose (%.2f, %.2f) is blocked\n",
                     path.c_str(), doc.robot.x, doc.robot.y);
        ++problems;
    }
    if (problems > 0) {
        std::fprintf(stderr, "tamp check: %d problem%s in %s\n", problems, problems == 1 ? "" : "s",
                     path.c_str());
        return kExitBadInput;
    }
    std::printf("\nok\n");
    return kExitOk;
}

} // namespace

CommandSpec checkCommand() {
    CommandSpec spec;
    spec.name = "check";
    spec.summary = "load a world and report entities, surfaces, collisions";
    spec.usage = "tamp check WORLD [--robot URDF [--srdf SRDF]]";
    spec.description =
        "Loads a world file (docs/world-format.md) and prints its entities, support surfaces and "
        "goals. Reports load errors with file:line, initial collisions between entities, items "
        "that float above every surface, a blocked robot start, and a robot description (the "
        "world's <robot urdf>, or --robot) the planner cannot use. Exit 0 when clean, 1 "
        "otherwise.";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = robotOptions();
    spec.run = run;
    return spec;
}

} // namespace ts::cli
