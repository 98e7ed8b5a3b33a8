// SPDX-License-Identifier: Apache-2.0
#include "robot/robot_files.h"

#include "robot/srdf.h"

namespace ts::robot {

core::Result<RobotModelPtr> loadRobot(const RobotFiles& files, ModelOptions options,
                                      UrdfOptions urdfOptions, const core::LogSink& log) {
    if (files.urdf.empty()) return core::fail(core::badInput("no URDF file given"));
    urdfOptions.packagePath.insert(urdfOptions.packagePath.begin(), files.packagePath.begin(),
                                   files.packagePath.end());
    auto urdf = loadUrdf(files.urdf, urdfOptions, log);
    if (!urdf) return core::fail(std::move(urdf.error()));
    if (!files.srdf.empty()) {
        auto srdf = loadSrdf(files.srdf, log);
        if (!srdf) return core::fail(std::move(srdf.error()));
        if (auto ok = applySrdf(*srdf, *urdf, options, log); !ok)
            return core::fail(std::move(ok.error().within("with SRDF " + files.srdf)));
    }
    auto model = RobotModel::build(*urdf, options);
    if (!model) return core::fail(std::move(model.error().within("in " + files.urdf)));
    return model;
}

} // namespace ts::robot
