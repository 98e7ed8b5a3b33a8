// SPDX-License-Identifier: Apache-2.0
#pragma once

// The bundled TIAGo URDF edited into the shapes users' descriptions come in (issue 18): for
// tests/robot and the CLI tests of --robot and <robot urdf>. Edits are text replacements that
// fail the test when their anchor is gone.

#include <string>

#include <gtest/gtest.h>

#include "core/text_file.h"

namespace ts::testing {

inline std::string bundled() {
    return core::readTextFile(std::string(TS_SOURCE_DIR) + "/assets/tiago/tiago.urdf").value();
}

/// Moves the <joint name="NAME"> element in front of the one named `before`.
inline void moveJoint(std::string& t, const std::string& name, const std::string& before) {
    const auto from = t.find("  <joint name=\"" + name + "\"");
    ASSERT_NE(from, std::string::npos) << name;
    const auto to = t.find("</joint>\n", from) + 9;
    const std::string block = t.substr(from, to - from);
    t.erase(from, to - from);
    const auto at = t.find("  <joint name=\"" + before + "\"");
    ASSERT_NE(at, std::string::npos) << before;
    t.insert(at, block);
}

inline void replace(std::string& t, const std::string& from, const std::string& to) {
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
}

/// The bundled TIAGo as a xacro expansion lays it out.
inline std::string realStyle() {
    std::string t = bundled();
    moveJoint(t, "head_1_joint", "torso_lift_joint");
    moveJoint(t, "head_2_joint", "torso_lift_joint");
    moveJoint(t, "gripper_left_finger_joint", "arm_1_joint");
    replace(t, R"(<joint name="wheel_right_joint" type="fixed">)",
            R"(<joint name="wheel_right_joint" type="continuous">)");
    replace(t, R"(<joint name="wheel_left_joint" type="fixed">)",
            R"(<joint name="wheel_left_joint" type="continuous">)");
    replace(t, "</robot>", R"(  <link name="suspension_link"/>
  <joint name="suspension_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="suspension_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.01" upper="0.01" velocity="1" effort="1"/>
  </joint>
  <transmission name="wheel_right_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="wheel_right_joint"><hardwareInterface>VelocityJointInterface</hardwareInterface></joint>
  </transmission>
  <gazebo reference="wheel_right_link"><mu1>1.0</mu1></gazebo>
</robot>)");
    return t;
}

} // namespace ts::testing
