// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: URDF text through the parser, the model builder and FK.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "robot/robot_model.h"
#include "robot/urdf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto urdf = ts::robot::parseUrdf(text, "fuzz.urdf");
    if (!urdf) return 0;
    auto model = ts::robot::RobotModel::build(*urdf);
    if (!model) return 0;
    ts::robot::KinematicsData kin(**model);
    ts::robot::forwardKinematics(**model, kin, (*model)->neutral());
    return 0;
}
