// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: SRDF text through parseSrdf, then applySrdf against the bundled TIAGo's
// URDF and the model builder with the options it fills (groups, named poses, pairs).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "robot/robot_model.h"
#include "robot/srdf.h"
#include "robot/urdf.h"

namespace {

const ts::robot::UrdfRobot* tiago() {
    static const auto urdf = [] {
        ts::robot::UrdfOptions options;
        options.meshes = ts::robot::MeshCheck::Skip;
        return ts::robot::loadUrdf(TS_SOURCE_DIR "/assets/tiago/tiago.urdf", options);
    }();
    return urdf ? &*urdf : nullptr;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto srdf = ts::robot::parseSrdf(text, "fuzz.srdf");
    if (!srdf) return 0;
    const ts::robot::UrdfRobot* urdf = tiago();
    if (urdf == nullptr) __builtin_trap(); // the bundled URDF must load
    ts::robot::ModelOptions options;
    if (!ts::robot::applySrdf(*srdf, *urdf, options)) return 0;
    auto model = ts::robot::RobotModel::build(*urdf, options);
    if (!model) return 0;
    ts::robot::KinematicsData kin(**model);
    ts::robot::forwardKinematics(**model, kin, (*model)->neutral());
    return 0;
}
