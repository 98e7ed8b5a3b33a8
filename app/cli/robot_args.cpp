// SPDX-License-Identifier: Apache-2.0
#include "robot_args.h"

#include <filesystem>

#include "tamp/world_robot.h"
#include "world/world_document.h"

namespace ts::cli {

std::vector<OptionSpec> robotOptions() {
    return {
        {"robot", "URDF",
         "the robot's URDF, over the world's <robot urdf> (default: the bundled TIAGo)"},
        {"srdf", "SRDF", "its MoveIt SRDF (groups, named poses, collision pairs)"},
        {"package-path", "DIR", "a folder searched first for package:// meshes", true},
    };
}

core::Result<robot::RobotModelPtr> robotFor(const ParsedArgs& args, const world::WorldDocument* doc,
                                            const core::LogSink& log) {
    world::RobotDescription d = doc ? doc->robotDescription : world::RobotDescription{};
    // Paths on the command line are relative to the working folder.
    auto absolute = [](const std::string& p) {
        std::error_code ec;
        const auto a = std::filesystem::absolute(p, ec);
        return ec ? p : a.lexically_normal().string();
    };
    if (auto urdf = args.value("robot")) {
        if (urdf->empty()) return core::fail(core::badInput("--robot expects a URDF file"));
        d = world::RobotDescription{};
        d.urdf = absolute(*urdf);
    }
    if (auto srdf = args.value("srdf")) {
        if (srdf->empty()) return core::fail(core::badInput("--srdf expects an SRDF file"));
        d.srdf = absolute(*srdf);
    }
    if (d.urdf.empty() && !d.srdf.empty())
        return core::fail(core::badInput(
            "--srdf needs --robot or a world with <robot urdf=...> (the bundled TIAGo has its "
            "own groups)"));
    std::vector<std::string> packages;
    for (const auto& p : args.values("package-path"))
        packages.push_back(absolute(p));
    return tamp::worldRobot(d, packages, log);
}

} // namespace ts::cli
