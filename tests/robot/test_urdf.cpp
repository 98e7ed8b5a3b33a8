// SPDX-License-Identifier: Apache-2.0
#include <filesystem>

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "robot/robot_model.h"
#include "robot/urdf.h"

using namespace ts;
using namespace ts::robot;

namespace {

const char* kTwoLink = R"(<?xml version="1.0"?>
<robot name="arm2">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base"><inertial><mass value="1"/></inertial></link>
  <link name="upper">
    <visual><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry>
      <material name="red"/></visual>
    <collision><geometry><mesh filename="package://arm2/meshes/upper.stl" scale="2 2 2"/></geometry></collision>
  </link>
  <link name="lower"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="upper"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/><origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/><limit lower="-2" upper="2" velocity="1" effort="10"/>
    <dynamics damping="0.1"/><mimic joint="shoulder"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="lower"/><child link="tip"/><axis xyz="0 0 2"/>
    <limit lower="0" upper="0.1" velocity="0.5" effort="10"/>
  </joint>
  <transmission name="t"/>
  <sensor name="s"/>
</robot>
)";

core::Error parseError(const std::string& text) {
    auto r = parseUrdf(text, "bad.urdf");
    EXPECT_FALSE(r) << "expected an error for:\n" << text;
    return r ? core::Error{} : r.error();
}

std::string robotWith(const std::string& body) {
    return "<robot name=\"r\">\n" + body + "\n</robot>\n";
}

} // namespace

TEST(Urdf, ParsesGenericRobot) {
    UrdfOptions options;
    options.meshes = MeshCheck::Skip; // the text names a package that is not installed
    auto r = parseUrdf(kTwoLink, "arm2.urdf", options);
    ASSERT_TRUE(r) << r.error().format();
    EXPECT_EQ(r->name, "arm2");
    ASSERT_EQ(r->links.size(), 4u);
    ASSERT_EQ(r->joints.size(), 3u);
    EXPECT_EQ(r->joints[0].type, JointType::Continuous);
    EXPECT_TRUE(r->joints[2].axis.isApprox(Eigen::Vector3d::UnitZ()));
    ASSERT_EQ(r->links[1].visuals.size(), 1u);
    ASSERT_TRUE(r->links[1].visuals[0].rgba);
    EXPECT_DOUBLE_EQ((*r->links[1].visuals[0].rgba)[0], 1.0);
    ASSERT_EQ(r->links[1].collisions.size(), 1u);
    const auto* mesh = std::get_if<Mesh>(&r->links[1].collisions[0].geometry);
    ASSERT_NE(mesh, nullptr);
    EXPECT_DOUBLE_EQ(mesh->scale.x(), 2.0);
    EXPECT_TRUE(mesh->path.empty());
    // The elbow mimics the shoulder (urdfdom reads <mimic>; it is no longer a warning).
    ASSERT_TRUE(r->joints[1].mimic);
    EXPECT_EQ(r->joints[1].mimic->joint, "shoulder");
    EXPECT_DOUBLE_EQ(r->joints[1].mimic->multiplier, 1.0);
    // <sensor> is reported with its line; transmission, inertial, dynamics are not.
    ASSERT_EQ(r->warnings.size(), 1u) << r->warnings.front();
    EXPECT_EQ(r->warnings[0].find("arm2.urdf:25"), 0u) << r->warnings[0];
    EXPECT_NE(r->warnings[0].find("<sensor>"), std::string::npos) << r->warnings[0];

    auto model = RobotModel::build(*r);
    ASSERT_TRUE(model) << model.error().format();
    const RobotModel& m = **model;
    EXPECT_EQ(m.nq(), 2); // shoulder, slide: the elbow follows the shoulder
    EXPECT_EQ(*m.qIndex("slide"), 1);
    EXPECT_FALSE(m.qIndex("elbow"));
    KinematicsData data(m);
    Eigen::VectorXd q(2);
    q << 0.0, 0.05;
    forwardKinematics(m, data, q);
    EXPECT_TRUE(data.world_T_frame[std::size_t(*m.frame("tip"))].translation().isApprox(
        Eigen::Vector3d(0, 0, 0.55)));
    q << M_PI / 2, 0.0; // shoulder about y swings the elbow to +x
    forwardKinematics(m, data, q);
    EXPECT_TRUE(data.world_T_frame[std::size_t(*m.frame("lower"))].translation().isApprox(
        Eigen::Vector3d(0.5, 0, 0), 1e-12));
    EXPECT_FALSE(m.withinLimits(Eigen::Vector2d(0, 0.2)));
    EXPECT_TRUE(m.withinLimits(Eigen::Vector2d(100, 0.1)));
}

TEST(Urdf, ErrorsCarryLineNumbers) {
    auto e = parseError("<robot name=\"r\">\n<link name=\"a\">\n</robot>");
    EXPECT_EQ(e.code, core::ErrorCode::BadInput);
    ASSERT_TRUE(e.location);
    EXPECT_GT(e.location->line, 0);

    e = parseError(robotWith(
        "<link name=\"a\"/>\n<link name=\"b\"/>\n"
        "<joint name=\"j\" type=\"hinge\"><parent link=\"a\"/><child link=\"b\"/></joint>"));
    ASSERT_TRUE(e.location);
    EXPECT_EQ(e.location->line, 4);
    EXPECT_NE(e.message.find("hinge"), std::string::npos);

    e = parseError(
        robotWith("<link name=\"a\"/>\n<link name=\"b\"/>\n"
                  "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"c\"/>"
                  "<limit lower=\"0\" upper=\"1\"/></joint>"));
    EXPECT_NE(e.message.find("unknown child link 'c'"), std::string::npos);

    e = parseError(robotWith(
        "<link name=\"a\">\n<visual><geometry><box size=\"1 2\"/></geometry></visual></link>"));
    ASSERT_TRUE(e.location);
    EXPECT_EQ(e.location->line, 3);

    e = parseError(robotWith("<link name=\"a\"/>\n<link name=\"b\"/>\n<link name=\"a\"/>"));
    EXPECT_NE(e.message.find("duplicate link"), std::string::npos);
    EXPECT_EQ(e.location->line, 4);

    e = parseError(robotWith("<link name=\"a\"/>\n<link name=\"b\"/>"));
    EXPECT_NE(e.message.find("more than one root"), std::string::npos);

    e = parseError(robotWith(
        "<link name=\"r\"/><link name=\"a\"/>\n<link name=\"b\"/>\n"
        "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
        "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>"));
    EXPECT_NE(e.message.find("cycle"), std::string::npos);

    e = parseError(
        robotWith("<link name=\"a\"/>\n<link name=\"b\"/>\n"
                  "<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
                  "<limit lower=\"1\" upper=\"0\"/></joint>"));
    EXPECT_NE(e.message.find("lower limit above upper"), std::string::npos);

    e = parseError(
        robotWith("<link name=\"a\"/>\n<link name=\"b\"/>\n"
                  "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
                  "<origin xyz=\"0 nan 0\"/></joint>"));
    EXPECT_NE(e.message.find("xyz"), std::string::npos);

    e = parseError("<world/>");
    EXPECT_NE(e.message.find("<robot>"), std::string::npos);
    e = parseError("");
    EXPECT_EQ(e.code, core::ErrorCode::BadInput);
}

TEST(Urdf, MissingFile) {
    auto r = loadUrdf("/nonexistent/robot.urdf");
    ASSERT_FALSE(r);
}

TEST(Urdf, BundledTiagoLoadsWithoutWarnings) {
    auto r = loadUrdf(std::string(TS_SOURCE_DIR) + "/assets/tiago/tiago.urdf");
    ASSERT_TRUE(r) << r.error().format();
    EXPECT_TRUE(r->warnings.empty()) << r->warnings.front();
}

// Inputs that once crashed or hung the fuzzer: each must parse or fail cleanly.
TEST(Urdf, FuzzRegressions) {
    const std::filesystem::path dir =
        std::filesystem::path(TS_SOURCE_DIR) / "tests/fuzz/regressions/fuzz_urdf";
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) GTEST_SKIP() << "no regression folder";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        auto text = core::readTextFile(entry.path().string());
        ASSERT_TRUE(text);
        auto r = parseUrdf(*text, entry.path().string());
        if (r) {
            auto m = RobotModel::build(*r);
            if (m) {
                KinematicsData data(**m);
                forwardKinematics(**m, data, (*m)->neutral());
            }
        }
        ++count;
    }
    std::printf("replayed %d inputs\n", count);
}

TEST(Urdf, UnsupportedGeometryIsAWarningNotAnError) {
    auto r = parseUrdf(robotWith("<link name=\"a\">\n"
                                 "<collision><geometry><cone radius=\"1\" length=\"2\"/></geometry>"
                                 "</collision>\n"
                                 "<collision><geometry><sphere radius=\"0.1\"/></geometry>"
                                 "</collision></link>"),
                       "other.urdf");
    ASSERT_TRUE(r) << r.error().format();
    ASSERT_EQ(r->links.size(), 1u);
    EXPECT_EQ(r->links[0].collisions.size(), 1u);
    ASSERT_EQ(r->warnings.size(), 1u);
    EXPECT_EQ(r->warnings[0].find("other.urdf:3"), 0u) << r->warnings[0];
    EXPECT_NE(r->warnings[0].find("<cone>"), std::string::npos) << r->warnings[0];
}
