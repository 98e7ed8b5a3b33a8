// SPDX-License-Identifier: Apache-2.0
// URDF loading through urdfdom (issue 18): a xacro-style TIAGo with package:// meshes from
// three packages, package resolution, mimic and planar joints, bad input, and FK cross-checked
// against urdfdom's own frame tree composed here.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "core/text_file.h"
#include "robot/package_path.h"
#include "robot/robot_model.h"
#include "robot/urdf.h"

using namespace ts;
using namespace ts::robot;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(TS_SOURCE_DIR) / "tests/robot/data";

std::string miniTiago() {
    return (kData / "mini_tiago.urdf").string();
}

// ROS 1 workspace for two packages, a ROS 2 prefix for the third.
void setRosEnvironment() {
    ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (kData / "ws/src").string()).c_str(), 1);
    ::setenv("AMENT_PREFIX_PATH", (kData / "ament").string().c_str(), 1);
}

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& tag) {
        path = fs::temp_directory_path() / ("ts_urdf_" + tag + "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    void write(const std::string& name, const std::string& text) const {
        fs::create_directories((path / name).parent_path());
        std::ofstream(path / name) << text;
    }
};

core::Error parseError(const std::string& text, const std::string& file = "bad.urdf") {
    UrdfOptions o;
    o.meshes = MeshCheck::Skip;
    auto r = parseUrdf(text, file, o);
    EXPECT_FALSE(r) << "expected an error for:\n" << text;
    return r ? core::Error{} : r.error();
}

std::string robotWith(const std::string& body) {
    return "<robot name=\"r\">\n" + body + "\n</robot>\n";
}

const char* kLinkAB = "<link name=\"a\"/>\n<link name=\"b\"/>\n";

// ---------------------------------------------------------------------------------------
// The reference: urdfdom's tree, composed with Eigen independently of RobotModel.

Eigen::Isometry3d fromUrdfdom(const urdf::Pose& p) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    return T;
}

// Joint values by name for configuration q of `model` (mimics resolved from urdfdom's data).
std::map<std::string, double> jointValues(const urdf::ModelInterface& u, const RobotModel& model,
                                          const Eigen::VectorXd& q) {
    std::map<std::string, double> v;
    std::function<double(const std::string&)> value = [&](const std::string& name) -> double {
        if (auto it = v.find(name); it != v.end()) return it->second;
        const auto& j = u.joints_.at(name);
        double x = 0;
        if (j->mimic)
            x = j->mimic->multiplier * value(j->mimic->joint_name) + j->mimic->offset;
        else if (j->type != urdf::Joint::FIXED)
            x = q[*model.qIndex(name)];
        v[name] = x;
        return x;
    };
    for (const auto& [name, j] : u.joints_)
        value(name);
    return v;
}

std::map<std::string, Eigen::Isometry3d> urdfdomFk(const urdf::ModelInterface& u,
                                                   const std::map<std::string, double>& values) {
    std::map<std::string, Eigen::Isometry3d> out;
    std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> walk =
        [&](const urdf::Link& link, const Eigen::Isometry3d& world_T_link) {
            out[link.name] = world_T_link;
            for (const auto& j : link.child_joints) {
                const Eigen::Vector3d axis =
                    Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
                const double x = values.at(j->name);
                Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
                if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
                    motion.linear() = Eigen::AngleAxisd(x, axis).toRotationMatrix();
                else if (j->type == urdf::Joint::PRISMATIC)
                    motion.translation() = x * axis;
                walk(*u.links_.at(j->child_link_name),
                     world_T_link * fromUrdfdom(j->parent_to_joint_origin_transform) * motion);
            }
        };
    walk(*u.getRoot(), Eigen::Isometry3d::Identity());
    return out;
}

// Largest position (m) and rotation (matrix entry) difference over every link, for `configs`
// random configurations within the limits (unbounded joints in [-pi, pi]).
std::pair<double, double> crossCheck(const std::string& text, const RobotModel& model, int configs,
                                     std::uint32_t seed) {
    std::string plain = text;
    // urdfdom 3.0 does not know our <capsule> extension: the reference reads it as a cylinder
    // (geometry does not enter FK).
    for (std::size_t at = plain.find("<capsule"); at != std::string::npos;
         at = plain.find("<capsule", at))
        plain.replace(at, 8, "<cylinder");
    const auto u = urdf::parseURDF(plain);
    EXPECT_TRUE(u);
    if (!u) return {1e9, 1e9};
    std::mt19937 rng(seed);
    KinematicsData data(model);
    double dp = 0, dr = 0;
    for (int k = 0; k < configs; ++k) {
        Eigen::VectorXd q(model.nq());
        for (int i = 0; i < model.nq(); ++i) {
            double lo = model.lowerLimits()[i], hi = model.upperLimits()[i];
            if (!std::isfinite(lo)) lo = -M_PI;
            if (!std::isfinite(hi)) hi = M_PI;
            q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        forwardKinematics(model, data, q);
        const auto ref = urdfdomFk(*u, jointValues(*u, model, q));
        EXPECT_EQ(ref.size(), std::size_t(model.linkCount()));
        for (const auto& [name, T] : ref) {
            const auto f = model.frame(name);
            EXPECT_TRUE(f) << name;
            if (!f) continue;
            const Eigen::Isometry3d& ours = data.world_T_frame[std::size_t(*f)];
            dp = std::max(dp, (ours.translation() - T.translation()).norm());
            dr = std::max(dr, (ours.linear() - T.linear()).cwiseAbs().maxCoeff());
        }
    }
    return {dp, dr};
}

// A random tree in URDF: every joint type, unnormalised axes, arbitrary rpy, mimic chains.
std::string randomRobot(std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::ostringstream s;
    s.precision(17);
    s << "<robot name=\"random\">\n<link name=\"l0\"/>\n";
    std::vector<std::string> movable;
    for (int i = 1; i < 25; ++i) {
        const int parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
        const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
        static const char* kTypes[] = {"fixed", "revolute", "continuous", "prismatic"};
        s << "<link name=\"l" << i << "\"><collision><geometry><sphere radius=\"0.01\"/>"
          << "</geometry></collision></link>\n";
        s << "<joint name=\"j" << i << "\" type=\"" << kTypes[kind] << "\">"
          << "<parent link=\"l" << parent << "\"/><child link=\"l" << i << "\"/>"
          << "<origin xyz=\"" << u(rng) << " " << u(rng) << " " << u(rng) << "\" rpy=\""
          << 3 * u(rng) << " " << 3 * u(rng) << " " << 3 * u(rng) << "\"/>";
        if (kind != 0)
            s << "<axis xyz=\"" << u(rng) << " " << u(rng) << " " << 2 * u(rng) << "\"/>";
        if (kind == 1 || kind == 3)
            s << "<limit lower=\"-1.5\" upper=\"" << 1 + u(rng)
              << "\" effort=\"1\" velocity=\"1\"/>";
        if (kind != 0 && !movable.empty() && u(rng) > 0.4) {
            const auto& master = movable[std::size_t(
                std::uniform_int_distribution<int>(0, int(movable.size()) - 1)(rng))];
            s << "<mimic joint=\"" << master << "\" multiplier=\"" << 2 * u(rng) << "\" offset=\""
              << u(rng) << "\"/>";
        }
        s << "</joint>\n";
        if (kind != 0) movable.push_back("j" + std::to_string(i));
    }
    s << "</robot>\n";
    return s.str();
}

} // namespace

// ---------------------------------------------------------------------------------------

TEST(UrdfDom, MiniTiagoLoadsThroughTheRosEnvironment) {
    setRosEnvironment();
    std::vector<std::string> logged;
    core::LogSink log([&](core::LogLevel, std::string_view m) { logged.emplace_back(m); });
    auto r = loadUrdf(miniTiago(), {}, log);
    ASSERT_TRUE(r) << r.error().format();
    // gazebo, transmission and ros2_control are skipped quietly; nothing else to report.
    EXPECT_TRUE(r->warnings.empty()) << r->warnings.front();
    EXPECT_TRUE(logged.empty());
    EXPECT_EQ(r->links.size(), 25u);
    EXPECT_EQ(r->joints.size(), 24u);
    std::map<std::string, const UrdfJoint*> joints;
    for (const auto& j : r->joints)
        joints[j.name] = &j;
    EXPECT_EQ(joints.at("wheel_left_joint")->type, JointType::Continuous);
    EXPECT_EQ(joints.at("caster_front_right_2_joint")->type, JointType::Continuous);
    ASSERT_TRUE(joints.at("gripper_right_finger_joint")->mimic);
    EXPECT_EQ(joints.at("gripper_right_finger_joint")->mimic->joint, "gripper_left_finger_joint");

    std::map<std::string, const UrdfLink*> links;
    for (const auto& l : r->links)
        links[l.name] = &l;
    // Each package from its own place: DIR/PKG, DIR/**/PKG with package.xml, PREFIX/share/PKG.
    const auto& base = std::get<Mesh>(links.at("base_link")->collisions.at(0).geometry);
    EXPECT_EQ(base.path,
              (kData / "ws/src/mini_tiago_description/meshes/base/base_collision.stl").string());
    ASSERT_TRUE(base.data);
    EXPECT_EQ(base.data->triangles.size(), 12u);
    const auto& finger =
        std::get<Mesh>(links.at("gripper_left_finger_link")->visuals.at(0).geometry);
    EXPECT_EQ(finger.path,
              (kData / "ws/src/grippers/mini_gripper_description/meshes/gripper_finger_link.stl")
                  .string());
    EXPECT_DOUBLE_EQ(finger.scale.x(), 0.001); // an 80 mm finger in millimetres: within limits
    const auto& head = std::get<Mesh>(links.at("head_2_link")->collisions.at(0).geometry);
    EXPECT_EQ(head.path, (kData / "ament/share/mini_head_description/meshes/head_2.obj").string());
    ASSERT_TRUE(head.data);
    // Materials by name reach the visuals.
    ASSERT_TRUE(links.at("wheel_left_link")->visuals.at(0).rgba);
    EXPECT_NEAR((*links.at("wheel_left_link")->visuals.at(0).rgba)[0], 0.2, 1e-6);

    auto model = RobotModel::build(*r);
    ASSERT_TRUE(model) << model.error().format();
    const RobotModel& m = **model;
    // 2 wheels + 2 caster joints + torso + 7 arm + 1 finger (the other mimics it) + 2 head.
    EXPECT_EQ(m.nq(), 15);
    EXPECT_FALSE(m.qIndex("gripper_right_finger_joint"));
    // Without an SRDF the groups come from TIAGo's joint names.
    EXPECT_EQ(m.groups().arm.size(), 7u);
    EXPECT_EQ(m.groups().torso, std::vector<int>{*m.qIndex("torso_lift_joint")});
    EXPECT_EQ(m.groups().gripper, std::vector<int>{*m.qIndex("gripper_left_finger_joint")});
    EXPECT_EQ(m.groups().head.size(), 2u);
    EXPECT_EQ(m.groups().tool, *m.frame("arm_tool_link"));
    // The mimic finger opens with the other: both fingers 3 cm from their closed positions,
    // in opposite directions.
    KinematicsData data(m);
    Eigen::VectorXd q = m.neutral();
    forwardKinematics(m, data, q);
    const auto left = *m.frame("gripper_left_finger_link");
    const auto right = *m.frame("gripper_right_finger_link");
    const Eigen::Vector3d l0 = data.world_T_frame[std::size_t(left)].translation();
    const Eigen::Vector3d r0 = data.world_T_frame[std::size_t(right)].translation();
    q[*m.qIndex("gripper_left_finger_joint")] = 0.03;
    forwardKinematics(m, data, q);
    const Eigen::Vector3d dl = data.world_T_frame[std::size_t(left)].translation() - l0;
    const Eigen::Vector3d dr = data.world_T_frame[std::size_t(right)].translation() - r0;
    EXPECT_NEAR(dl.norm(), 0.03, 1e-12);
    EXPECT_NEAR(dr.norm(), 0.03, 1e-12);
    EXPECT_NEAR(dl.dot(dr), -0.03 * 0.03, 1e-12);
}

TEST(UrdfDom, ExplicitPackageFoldersAloneFindEverything) {
    UrdfOptions o;
    o.useEnvironment = false;
    o.packagePath = {(kData / "ws/src").string(), (kData / "ament/share").string()};
    auto r = loadUrdf(miniTiago(), o);
    ASSERT_TRUE(r) << r.error().format();
}

TEST(UrdfDom, MissingPackageNamesTheLinkTheUriAndTheFolders) {
    UrdfOptions o;
    o.useEnvironment = false;
    o.packagePath = {(kData / "ws/src").string()};
    auto r = loadUrdf(miniTiago(), o);
    ASSERT_FALSE(r);
    const std::string msg = r.error().format();
    EXPECT_EQ(r.error().code, core::ErrorCode::BadInput);
    EXPECT_NE(msg.find("link 'head_2_link'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("package://mini_head_description/meshes/head_2.obj"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find((kData / "ws/src").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("(URDF folder)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("mini_tiago.urdf:"), std::string::npos) << msg; // the <visual>'s line
    // Both the visual and the collision are reported.
    EXPECT_NE(msg.find("1 more problem"), std::string::npos) << msg;
}

TEST(UrdfDom, PackageResolverRules) {
    PackageResolver none(PackageSearch{});
    EXPECT_FALSE(none.findPackage("mini_tiago_description"));
    PackageResolver ros(PackageSearch{{}, {(kData / "ws").string()}, {}});
    // Below DIR at any depth (bounded), with a package.xml.
    EXPECT_EQ(ros.findPackage("mini_gripper_description"),
              (kData / "ws/src/grippers/mini_gripper_description").string());
    // A folder without package.xml is not a package further down...
    EXPECT_FALSE(ros.findPackage("grippers"));
    // ...but DIR/PKG itself is.
    PackageResolver direct(PackageSearch{{(kData / "ws/src").string()}, {}, {}});
    EXPECT_TRUE(direct.findPackage("grippers"));
    // DIR itself when it is the package.
    PackageResolver self(
        PackageSearch{{(kData / "ws/src/mini_tiago_description").string()}, {}, {}});
    EXPECT_TRUE(self.findPackage("mini_tiago_description"));
    PackageResolver ament(PackageSearch{{}, {}, {"/nonexistent", (kData / "ament").string()}});
    EXPECT_EQ(ament.findPackage("mini_head_description"),
              (kData / "ament/share/mini_head_description").string());

    auto bad = ament.resolve("http://example.com/mesh.stl", "/tmp");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("scheme"), std::string::npos);
    EXPECT_FALSE(ament.resolve("package:///meshes/x.stl", "/tmp"));
    auto missingFile = ament.resolve("package://mini_head_description/meshes/none.stl", "/tmp");
    ASSERT_FALSE(missingFile);
    EXPECT_NE(missingFile.error().message.find("has no file meshes/none.stl"), std::string::npos)
        << missingFile.error().message;

    const auto env = PackageSearch::fromEnvironment({"", "/x"});
    EXPECT_EQ(env.extra, std::vector<std::string>{"/x"});
}

TEST(UrdfDom, FileUrisAndRelativePaths) {
    TempDir dir("paths");
    const std::string cube = core::readTextFile((kData / "ws/src/mini_tiago_description/meshes/arm/"
                                                         "arm_1_collision.stl")
                                                    .string())
                                 .value();
    dir.write("meshes/a.stl", cube);
    dir.write("elsewhere/b.stl", cube);
    dir.write("robots/r.urdf",
              robotWith("<link name=\"a\"><collision><geometry><mesh filename=\"file://" +
                        (dir.path / "elsewhere/b.stl").string() +
                        "\"/></geometry></collision>\n"
                        "<visual><geometry><mesh filename=\"../meshes/a.stl\"/></geometry>"
                        "</visual></link>"));
    auto r = loadUrdf((dir.path / "robots/r.urdf").string(), UrdfOptions{{}, false});
    ASSERT_TRUE(r) << r.error().format();
    EXPECT_EQ(std::get<Mesh>(r->links[0].collisions[0].geometry).path,
              (dir.path / "elsewhere/b.stl").string());
    EXPECT_EQ(std::get<Mesh>(r->links[0].visuals[0].geometry).path,
              (dir.path / "meshes/a.stl").string());
}

TEST(UrdfDom, MeshOfTenMillionTrianglesIsRefusedByTheMeshLimits) {
    TempDir dir("huge");
    // A PLY header promising 10 million faces: refused before assimp allocates for them.
    dir.write("meshes/huge.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 10000000\n"
                                 "property list uchar int vertex_indices\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    dir.write("huge.urdf",
              robotWith("<link name=\"blob\">\n<collision><geometry>"
                        "<mesh filename=\"package://huge/meshes/huge.ply\"/></geometry>"
                        "</collision></link>"));
    auto r = loadUrdf((dir.path / "huge.urdf").string(), UrdfOptions{{}, false});
    ASSERT_FALSE(r);
    const std::string msg = r.error().format();
    EXPECT_NE(msg.find("link 'blob'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("huge.ply"), std::string::npos) << msg;
    EXPECT_NE(msg.find("huge.urdf:3"), std::string::npos) << msg;
    // Resolving without loading accepts it (the file exists).
    UrdfOptions resolveOnly{{}, false, MeshCheck::Resolve};
    EXPECT_TRUE(loadUrdf((dir.path / "huge.urdf").string(), resolveOnly));
}

TEST(UrdfDom, BadInputIsAClearErrorWithALine) {
    // Malformed XML.
    auto e = parseError("<robot name=\"r\">\n<link name=\"a\">\n<link name=\"b\"/>\n</robot>");
    EXPECT_NE(e.message.find("malformed XML"), std::string::npos) << e.message;
    ASSERT_TRUE(e.location);
    EXPECT_GT(e.location->line, 0);

    // A joint cycle away from the root: urdfdom accepts it (one root, r), we do not.
    e = parseError(robotWith(
        "<link name=\"r\"/>\n<link name=\"a\"/>\n<link name=\"b\"/>\n"
        "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
        "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>"));
    EXPECT_NE(e.message.find("cycle"), std::string::npos) << e.message;
    ASSERT_TRUE(e.location);
    EXPECT_GT(e.location->line, 1);

    // Missing parent link.
    e = parseError(robotWith(
        std::string(kLinkAB) +
        "<joint name=\"j\" type=\"fixed\"><parent link=\"ghost\"/><child link=\"b\"/></joint>"));
    EXPECT_NE(e.message.find("unknown parent link 'ghost'"), std::string::npos) << e.message;
    EXPECT_EQ(e.location->line, 4);

    // Zero-length axis (urdfdom takes it).
    e = parseError(robotWith(std::string(kLinkAB) +
                             "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
                             "<child link=\"b\"/>\n<axis xyz=\"0 0 0\"/></joint>"));
    EXPECT_NE(e.message.find("zero axis"), std::string::npos) << e.message;
    EXPECT_EQ(e.location->line, 5);

    // A link with two parents (urdfdom keeps the last).
    e = parseError(robotWith(
        "<link name=\"r\"/>\n" + std::string(kLinkAB) +
        "<joint name=\"j1\" type=\"fixed\"><parent link=\"r\"/><child link=\"b\"/></joint>\n"
        "<joint name=\"j2\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"));
    EXPECT_NE(e.message.find("child of more than one joint"), std::string::npos) << e.message;

    // Huge and NaN numbers.
    e = parseError(robotWith(std::string(kLinkAB) +
                             "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>"
                             "<child link=\"b\"/><origin xyz=\"0 1e300 0\"/></joint>"));
    EXPECT_NE(e.message.find("finite and at most"), std::string::npos) << e.message;
    e = parseError(robotWith("<link name=\"a\"><collision><geometry>"
                             "<sphere radius=\"nan\"/></geometry></collision></link>"));
    EXPECT_NE(e.message.find("radius"), std::string::npos) << e.message;

    // Floating joints are refused by name.
    e = parseError(robotWith(std::string(kLinkAB) +
                             "<joint name=\"free\" type=\"floating\"><parent link=\"a\"/>"
                             "<child link=\"b\"/></joint>"));
    EXPECT_NE(e.message.find("floating"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("planar"), std::string::npos) << e.message;

    // What only urdfdom refuses carries its captured message, at the joint's line.
    e = parseError(robotWith(std::string(kLinkAB) +
                             "<joint name=\"hinge\" type=\"revolute\"><parent link=\"a\"/>"
                             "<child link=\"b\"/></joint>"));
    EXPECT_NE(e.message.find("urdfdom"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("does not specify limits"), std::string::npos) << e.message;
    EXPECT_EQ(e.location->line, 4);
    e = parseError("<robot name=\"r\" version=\"2.0\"><link name=\"a\"/></robot>");
    EXPECT_NE(e.message.find("version"), std::string::npos) << e.message;

    // An element urdfdom drops while keeping the link is an error, not lost geometry.
    e = parseError(robotWith("<link name=\"a\">\n<collision><geometry><box size=\"1 2\"/>"
                             "</geometry></collision>\n<collision><geometry>"
                             "<sphere radius=\"1\"/></geometry></collision></link>"));
    EXPECT_NE(e.message.find("could not read this <collision>"), std::string::npos) << e.message;
    EXPECT_EQ(e.location->line, 3);

    // Mimicking something that is not there.
    e = parseError(robotWith(std::string(kLinkAB) +
                             "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
                             "<child link=\"b\"/><mimic joint=\"nobody\"/></joint>"));
    EXPECT_NE(e.message.find("mimics unknown joint 'nobody'"), std::string::npos) << e.message;

    // Nesting deeper than TinyXML 1 (urdfdom's parser, recursive) should ever see.
    std::string deep = "<robot name=\"r\"><link name=\"a\"/><gazebo>";
    for (int i = 0; i < 200000; ++i)
        deep += "<x>";
    e = parseError(deep + "</robot>");
    EXPECT_NE(e.message.find("malformed XML"), std::string::npos) << e.message;

    // NUL bytes and empty text.
    static constexpr char kNul[] = "<robot name=\"r\">\0</robot>";
    e = parseError(std::string(kNul, sizeof(kNul) - 1));
    EXPECT_NE(e.message.find("NUL"), std::string::npos) << e.message;
    e = parseError("");
    EXPECT_EQ(e.code, core::ErrorCode::BadInput);
}

TEST(UrdfDom, MalformedInertialsDoNotCostGeometry) {
    // urdfdom would stop reading this link at the inertial and keep it without its collision.
    UrdfOptions o;
    o.meshes = MeshCheck::Skip;
    auto r = parseUrdf(robotWith("<link name=\"a\"><inertial><mass value=\"1\"/></inertial>"
                                 "<collision><geometry><sphere radius=\"0.1\"/></geometry>"
                                 "</collision></link>"),
                       "inertial.urdf", o);
    ASSERT_TRUE(r) << r.error().format();
    EXPECT_EQ(r->links[0].collisions.size(), 1u);
}

TEST(UrdfDom, PlanarJointBecomesThreeJoints) {
    UrdfOptions o;
    o.meshes = MeshCheck::Skip;
    auto r =
        parseUrdf(robotWith("<link name=\"odom\"/>\n<link name=\"base\"/>\n<link name=\"top\"/>\n"
                            "<joint name=\"floor\" type=\"planar\"><parent link=\"odom\"/>"
                            "<child link=\"base\"/><origin xyz=\"0 0 0.1\"/>"
                            "<axis xyz=\"0 0 1\"/></joint>\n"
                            "<joint name=\"mast\" type=\"fixed\"><parent link=\"base\"/>"
                            "<child link=\"top\"/><origin xyz=\"0.5 0 0\"/></joint>"),
                  "planar.urdf", o);
    ASSERT_TRUE(r) << r.error().format();
    EXPECT_EQ(r->joints[0].type, JointType::Planar);
    auto model = RobotModel::build(*r);
    ASSERT_TRUE(model) << model.error().format();
    const RobotModel& m = **model;
    ASSERT_EQ(m.nq(), 3);
    EXPECT_EQ(*m.qIndex("floor/x"), 0);
    EXPECT_EQ(*m.qIndex("floor/y"), 1);
    EXPECT_EQ(*m.qIndex("floor/theta"), 2);
    EXPECT_FALSE(m.qIndex("floor"));
    KinematicsData data(m);
    forwardKinematics(m, data, Eigen::Vector3d(1, 2, M_PI / 2));
    EXPECT_TRUE(data.world_T_frame[std::size_t(*m.frame("top"))].translation().isApprox(
        Eigen::Vector3d(1, 2.5, 0.1), 1e-12));
    ModelOptions groups;
    groups.groups = JointGroupNames{{"floor"}, {}, {}, {}, {}};
    auto grouped = RobotModel::build(*r, groups);
    ASSERT_TRUE(grouped) << grouped.error().format();
    EXPECT_EQ((*grouped)->groups().arm, (std::vector<int>{0, 1, 2}));
}

TEST(UrdfDom, MimicCyclesAndFixedMastersAreRefused) {
    UrdfOptions o;
    o.meshes = MeshCheck::Skip;
    auto cyc = parseUrdf(robotWith("<link name=\"r\"/>\n" + std::string(kLinkAB) +
                                   "<joint name=\"j1\" type=\"continuous\"><parent link=\"r\"/>"
                                   "<child link=\"a\"/><mimic joint=\"j2\"/></joint>\n"
                                   "<joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/>"
                                   "<child link=\"b\"/><mimic joint=\"j1\"/></joint>"),
                         "m.urdf", o);
    ASSERT_TRUE(cyc) << cyc.error().format();
    auto m = RobotModel::build(*cyc);
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().message.find("cycle"), std::string::npos) << m.error().message;

    auto fixed = parseUrdf(robotWith("<link name=\"r\"/>\n" + std::string(kLinkAB) +
                                     "<joint name=\"j1\" type=\"fixed\"><parent link=\"r\"/>"
                                     "<child link=\"a\"/></joint>\n"
                                     "<joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/>"
                                     "<child link=\"b\"/><mimic joint=\"j1\"/></joint>"),
                           "m.urdf", o);
    ASSERT_TRUE(fixed) << fixed.error().format();
    m = RobotModel::build(*fixed);
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().message.find("fixed"), std::string::npos) << m.error().message;
}

TEST(UrdfDom, GroupNamesMustExistWhenGiven) {
    auto r = loadUrdf(TS_SOURCE_DIR "/assets/tiago/tiago.urdf");
    ASSERT_TRUE(r) << r.error().format();
    ModelOptions o;
    o.groups = JointGroupNames{{"arm_1_joint", "arm_8_joint"}, {}, {}, {}, {}};
    auto m = RobotModel::build(*r, o);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, core::ErrorCode::NotFound);
    EXPECT_NE(m.error().message.find("'arm_8_joint'"), std::string::npos) << m.error().message;
    EXPECT_NE(m.error().message.find("'arm'"), std::string::npos) << m.error().message;
}

// FK cross-check (issue 18): our FK against urdfdom's frame tree composed in this file, on
// random configurations, for the bundled TIAGo, the mini TIAGo and random trees with mimics.
TEST(UrdfDom, ForwardKinematicsMatchesUrdfdomsTree) {
    setRosEnvironment();
    struct Case {
        std::string name, text;
    };
    std::vector<Case> cases{
        {"tiago", core::readTextFile(TS_SOURCE_DIR "/assets/tiago/tiago.urdf").value()},
        {"mini_tiago", core::readTextFile(miniTiago()).value()},
    };
    for (std::uint32_t s = 1; s <= 5; ++s)
        cases.push_back({"random" + std::to_string(s), randomRobot(s)});
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const std::uint32_t seed = 20261217;
        std::printf("%s: seed %u\n", c.name.c_str(), seed);
        UrdfOptions o;
        if (c.name == "tiago" || c.name.starts_with("random")) o.meshes = MeshCheck::Skip;
        auto r = parseUrdf(c.text, c.name == "mini_tiago" ? miniTiago() : c.name + ".urdf", o);
        ASSERT_TRUE(r) << r.error().format();
        auto model = RobotModel::build(*r);
        ASSERT_TRUE(model) << model.error().format();
        const auto [dp, dr] = crossCheck(c.text, **model, 200, seed);
        std::printf("%s: nq %d, %d links, max position error %.3g m, rotation %.3g\n",
                    c.name.c_str(), (*model)->nq(), (*model)->linkCount(), dp, dr);
        EXPECT_LT(dp, 1e-9);
        EXPECT_LT(dr, 1e-9);
    }
}

// The Jacobian with mimic joints: a mimic adds multiplier x its motion to its master's column.
TEST(UrdfDom, JacobianWithMimicsMatchesFiniteDifferences) {
    UrdfOptions o;
    o.meshes = MeshCheck::Skip;
    for (std::uint32_t s = 1; s <= 5; ++s) {
        auto r = parseUrdf(randomRobot(s), "random.urdf", o);
        ASSERT_TRUE(r) << r.error().format();
        auto model = RobotModel::build(*r);
        ASSERT_TRUE(model);
        const RobotModel& m = **model;
        std::mt19937 rng(s);
        std::uniform_real_distribution<double> u(-1, 1);
        Eigen::VectorXd q(m.nq());
        for (int i = 0; i < m.nq(); ++i)
            q[i] = u(rng);
        KinematicsData data(m), probe(m);
        forwardKinematics(m, data, q);
        for (FrameId f = 1; f < m.linkCount(); ++f) {
            Eigen::MatrixXd J(6, m.nq());
            frameJacobian(m, data, f, J);
            for (int i = 0; i < m.nq(); ++i) {
                const double h = 1e-6;
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                forwardKinematics(m, probe, qp);
                const Eigen::Vector3d pp = probe.world_T_frame[std::size_t(f)].translation();
                forwardKinematics(m, probe, qm);
                const Eigen::Vector3d pm = probe.world_T_frame[std::size_t(f)].translation();
                EXPECT_LT((J.col(i).head<3>() - (pp - pm) / (2 * h)).norm(), 1e-6)
                    << "seed " << s << " frame " << m.link(f).name << " q" << i;
            }
        }
    }
}
