// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: URDF text through urdfdom and our checks (robot/urdf.h), the model builder
// (mimic and planar joints, groups) and FK. Meshes are not resolved: the input names files.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "robot/robot_model.h"
#include "robot/urdf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ts::robot::UrdfOptions options;
    options.meshes = ts::robot::MeshCheck::Skip;
    options.useEnvironment = false;
    auto urdf = ts::robot::parseUrdf(text, "fuzz.urdf", options);
    if (!urdf) return 0;
    auto model = ts::robot::RobotModel::build(*urdf);
    if (!model) return 0;
    ts::robot::KinematicsData kin(**model);
    ts::robot::forwardKinematics(**model, kin, (*model)->neutral());
    return 0;
}
