// SPDX-License-Identifier: Apache-2.0
// `tamp export-ros RECORD --out DIR`: an execution record as ROS 2 messages (issue 18;
// engine/tamp/ros_export.h, docs/ros-replay.md).
#include <cstdio>
#include <optional>
#include <string>

#include "cli.h"
#include "robot_args.h"
#include "tamp/execution_record.h"
#include "tamp/ros_export.h"
#include "world/world_file.h"

namespace ts::cli {
namespace {

int run(const ParsedArgs& args) {
    const std::string path = args.positional.at(0);
    auto out = args.value("out");
    if (!out || out->empty())
        return reportError("export-ros", core::badInput("--out DIR is required"));
    auto record = tamp::ExecutionRecord::read(path);
    if (!record) return reportError("export-ros", record.error());
    // The robot the record was planned for: --robot, else its world's <robot urdf> (when the
    // world file can still be read), else the bundled TIAGo.
    std::optional<world::WorldDocument> world;
    if (!args.has("robot") && !record->world.empty()) {
        world::LoadReport report = world::loadWorldReport(record->world);
        if (report.document)
            world = std::move(*report.document);
        else
            std::fprintf(stderr,
                         "tamp export-ros: note: cannot read the record's world %s (%s): its "
                         "robot is taken to be the bundled TIAGo (give --robot otherwise)\n",
                         record->world.c_str(),
                         report.errors.empty() ? "?" : report.errors.front().message.c_str());
    }
    auto model = robotFor(args, world ? &*world : nullptr);
    if (!model) return reportError("export-ros", model.error());
    tamp::RosExportOptions options;
    options.frameId = args.valueOr("frame", options.frameId);
    if (options.frameId.empty())
        return reportError("export-ros", core::badInput("--frame must not be empty"));
    options.recordName = path;
    options.robotName = args.valueOr("robot", "bundled TIAGo (assets/tiago/tiago.urdf)");
    if (!args.has("robot") && world && !world->robotDescription.empty())
        options.robotName = world->robotDescription.path(world->robotDescription.urdf);
    auto exported = tamp::rosExport(*record, **model, options);
    if (!exported) {
        core::Error e = exported.error();
        e.within("in " + path);
        return reportError("export-ros", e);
    }
    if (auto st = tamp::writeRosExport(*exported, *out); !st)
        return reportError("export-ros", st.error());
    for (const auto& w : exported->warnings)
        std::fprintf(stderr, "tamp export-ros: warning: %s\n", w.c_str());
    int files = 0;
    for (const auto& s : exported->steps)
        files += int(s.files.size());
    std::printf("wrote %s/plan.yaml: %zu action(s), %zu step(s), %d message file(s), %zu note(s)\n",
                out->c_str(), record->trajectories.size(), exported->steps.size(), files,
                exported->warnings.size());
    return kExitOk;
}

} // namespace

CommandSpec exportRosCommand() {
    CommandSpec spec;
    spec.name = "export-ros";
    spec.summary = "write a run's motions as ROS 2 trajectories and paths";
    spec.usage = "tamp export-ros RECORD --out DIR [options]";
    spec.description =
        "Reads an execution record (tamp solve --record) and writes, for every executed action "
        "in order, one file per step: arm and torso motions as trajectory_msgs/msg/"
        "JointTrajectory (for arm_controller and torso_controller), gripper commands as a "
        "JointTrajectory of the finger joints (gripper_controller), base motions as "
        "nav_msgs/msg/Path; plan.yaml lists the steps with their files and times. Joint names "
        "and limits come from the robot's URDF (--robot, else the record's world's <robot urdf>, "
        "else the bundled TIAGo). A step the record moves faster than a URDF "
        "velocity limit is slowed down to it and noted (a warning here and in plan.yaml); a "
        "position outside the limits is an error. DIR is replaced as a whole: it may be new, "
        "empty or an earlier export; it is left as it was when anything fails. Exit 1 on bad "
        "input: a missing or malformed record, one the robot cannot follow (a joint its URDF "
        "lacks, a position outside the limits, a jump), an output path that is not a folder or "
        "cannot be written. See docs/ros-replay.md.";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {
        {"out", "DIR", "output folder (created if needed)"},
        {"frame", "ID", "frame_id of the base paths (default map)"},
    };
    for (auto& o : robotOptions())
        spec.options.push_back(std::move(o));
    spec.run = run;
    return spec;
}

} // namespace ts::cli
