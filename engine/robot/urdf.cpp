// SPDX-License-Identifier: Apache-2.0
#include "robot/urdf.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <tinyxml2.h>

#include "core/text_file.h"

namespace ts::robot {

using core::Error;
using core::Result;
using tinyxml2::XMLElement;

const char* toString(JointType type) {
    switch (type) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    }
    return "unknown";
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = xyz;
    return T;
}

namespace {

constexpr std::size_t kMaxUrdfBytes = 16u << 20;

class Parser {
public:
    Parser(std::string fileName, const core::LogSink& log)
        : file_(std::move(fileName)), log_(log) {}

    Result<UrdfRobot> run(std::string_view text) {
        tinyxml2::XMLDocument doc;
        const auto rc = doc.Parse(text.data(), text.size());
        if (rc != tinyxml2::XML_SUCCESS) {
            const char* what = doc.ErrorStr();
            return core::fail(
                core::badInput(std::string("malformed XML: ") + (what ? what : "parse error"),
                               {file_, doc.ErrorLineNum(), 0}));
        }
        const XMLElement* root = doc.RootElement();
        if (!root || std::string_view(root->Name()) != "robot")
            return core::fail(core::badInput("the root element must be <robot>",
                                             {file_, root ? root->GetLineNum() : 1, 0}));
        robot_.sourceFile = file_;
        robot_.name = attr(root, "name");
        if (robot_.name.empty()) error(root, "<robot> needs a name attribute");

        collectMaterials(root);
        for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string_view tag = e->Name();
            if (tag == "link")
                parseLink(e);
            else if (tag == "joint")
                parseJoint(e);
            else if (tag == "material")
                continue;
            else if (tag == "transmission" || tag == "gazebo" || tag == "ros2_control")
                continue; // simulation and control metadata: irrelevant to kinematics
            else
                warn(e, "ignoring unsupported element <" + std::string(tag) + ">");
        }
        checkTree(root);
        if (!errors_.empty()) {
            Error first = errors_.front();
            if (errors_.size() > 1)
                first.message += " (and " + std::to_string(errors_.size() - 1) + " more problem" +
                                 (errors_.size() > 2 ? "s" : "") + ")";
            return core::fail(std::move(first));
        }
        return std::move(robot_);
    }

private:
    static std::string attr(const XMLElement* e, const char* name) {
        const char* v = e->Attribute(name);
        return v ? std::string(v) : std::string();
    }

    void error(const XMLElement* e, std::string message) {
        errors_.push_back(core::badInput(std::move(message), {file_, e ? e->GetLineNum() : 0, 0}));
    }
    void warn(const XMLElement* e, const std::string& message) {
        std::string w = core::SourceLocation{file_, e->GetLineNum(), 0}.toString() + ": " + message;
        log_.warning(w);
        robot_.warnings.push_back(std::move(w));
    }

    // Parses exactly n finite numbers separated by whitespace.
    bool numbers(const XMLElement* e, const char* name, double* out, int n, bool required) {
        const char* v = e->Attribute(name);
        if (!v) {
            if (required)
                error(e, "<" + std::string(e->Name()) + "> needs attribute '" + name + "'");
            return false;
        }
        const char* p = v;
        const char* end = v + std::strlen(v);
        for (int i = 0; i < n; ++i) {
            while (p < end && std::isspace(static_cast<unsigned char>(*p)))
                ++p;
            if (p < end && *p == '+') ++p;
            double x = 0;
            auto [next, ec] = std::from_chars(p, end, x);
            if (ec != std::errc() || !std::isfinite(x)) {
                error(e, "attribute '" + std::string(name) + "' of <" + e->Name() + "> needs " +
                             std::to_string(n) + " number" + (n > 1 ? "s" : "") + ", got \"" + v +
                             "\"");
                return false;
            }
            out[i] = x;
            p = next;
        }
        while (p < end && std::isspace(static_cast<unsigned char>(*p)))
            ++p;
        if (p != end) {
            error(e, "attribute '" + std::string(name) + "' of <" + e->Name() +
                         "> has extra text: \"" + v + "\"");
            return false;
        }
        return true;
    }

    Eigen::Isometry3d origin(const XMLElement* parent) {
        const XMLElement* o = parent->FirstChildElement("origin");
        if (!o) return Eigen::Isometry3d::Identity();
        Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
        numbers(o, "xyz", xyz.data(), 3, false);
        numbers(o, "rpy", rpy.data(), 3, false);
        return poseFromXyzRpy(xyz, rpy);
    }

    bool positive(const XMLElement* e, const char* name, double& value, bool allowZero = false) {
        if (!numbers(e, name, &value, 1, true)) return false;
        if (value < 0 || (!allowZero && value == 0)) {
            error(e, "attribute '" + std::string(name) + "' of <" + e->Name() + "> must be " +
                         (allowZero ? "non-negative" : "positive"));
            return false;
        }
        return true;
    }

    std::optional<Geometry> geometry(const XMLElement* owner) {
        const XMLElement* g = owner->FirstChildElement("geometry");
        if (!g) {
            error(owner, "<" + std::string(owner->Name()) + "> needs a <geometry>");
            return std::nullopt;
        }
        const XMLElement* s = g->FirstChildElement();
        if (!s) {
            error(g, "<geometry> is empty");
            return std::nullopt;
        }
        const std::string_view tag = s->Name();
        if (tag == "box") {
            Box b;
            if (!numbers(s, "size", b.size.data(), 3, true)) return std::nullopt;
            if ((b.size.array() < 0).any()) {
                error(s, "box size must be non-negative");
                return std::nullopt;
            }
            return b;
        }
        if (tag == "cylinder" || tag == "capsule") {
            double r = 0, l = 0;
            if (!positive(s, "radius", r) || !positive(s, "length", l, true)) return std::nullopt;
            if (tag == "cylinder") return Cylinder{r, l};
            return Capsule{r, l};
        }
        if (tag == "sphere") {
            double r = 0;
            if (!positive(s, "radius", r)) return std::nullopt;
            return Sphere{r};
        }
        if (tag == "mesh") {
            Mesh m;
            m.filename = attr(s, "filename");
            if (m.filename.empty()) {
                error(s, "<mesh> needs a filename");
                return std::nullopt;
            }
            if (s->Attribute("scale") && !numbers(s, "scale", m.scale.data(), 3, true))
                return std::nullopt;
            m.path = resolveMesh(m.filename);
            if (m.path.empty()) warn(s, "mesh file '" + m.filename + "' not found");
            return m;
        }
        // Other robots' descriptions use extensions (SDF-style <cone/>, <ellipsoid/> ...):
        // the element is left out, the robot still loads.
        warn(s, "ignoring unsupported geometry <" + std::string(tag) + ">");
        return std::nullopt;
    }

    std::string resolveMesh(const std::string& filename) const {
        namespace fs = std::filesystem;
        if (file_.empty() || file_.front() == '<') return {};
        const fs::path folder = fs::path(file_).parent_path();
        std::vector<fs::path> candidates;
        std::string rest = filename;
        if (rest.starts_with("file://")) rest = rest.substr(7);
        if (rest.starts_with("package://")) {
            rest = rest.substr(10);
            const auto slash = rest.find('/');
            rest = slash == std::string::npos ? rest : rest.substr(slash + 1);
            candidates.push_back(folder / rest);
            candidates.push_back(folder.parent_path() / rest);
        } else if (fs::path(rest).is_absolute()) {
            candidates.emplace_back(rest);
        } else {
            candidates.push_back(folder / rest);
        }
        std::error_code ec;
        for (const auto& c : candidates)
            if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
        return {};
    }

    void collectMaterials(const XMLElement* root) {
        for (const XMLElement* m = root->FirstChildElement("material"); m;
             m = m->NextSiblingElement("material")) {
            if (auto rgba = color(m)) materials_[attr(m, "name")] = *rgba;
        }
    }

    std::optional<Eigen::Vector4d> color(const XMLElement* material) {
        const XMLElement* c = material->FirstChildElement("color");
        if (!c) return std::nullopt;
        Eigen::Vector4d rgba;
        if (!numbers(c, "rgba", rgba.data(), 4, true)) return std::nullopt;
        return rgba;
    }

    void parseLink(const XMLElement* e) {
        UrdfLink link;
        link.name = attr(e, "name");
        link.line = e->GetLineNum();
        if (link.name.empty()) error(e, "<link> needs a name attribute");
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string_view tag = c->Name();
            const bool visual = tag == "visual";
            if (visual || tag == "collision") {
                GeometryElement g;
                g.name = attr(c, "name");
                g.link_T_geometry = origin(c);
                auto geom = geometry(c);
                if (!geom) continue;
                g.geometry = std::move(*geom);
                if (visual) {
                    if (const XMLElement* m = c->FirstChildElement("material")) {
                        if (auto rgba = color(m))
                            g.rgba = rgba;
                        else if (auto it = materials_.find(attr(m, "name")); it != materials_.end())
                            g.rgba = it->second;
                    }
                    link.visuals.push_back(std::move(g));
                } else {
                    link.collisions.push_back(std::move(g));
                }
            } else if (tag != "inertial") {
                warn(c, "ignoring unsupported element <" + std::string(tag) + "> in link '" +
                            link.name + "'");
            }
        }
        robot_.links.push_back(std::move(link));
    }

    void parseJoint(const XMLElement* e) {
        UrdfJoint j;
        j.name = attr(e, "name");
        j.line = e->GetLineNum();
        if (j.name.empty()) error(e, "<joint> needs a name attribute");
        const std::string type = attr(e, "type");
        if (type == "fixed")
            j.type = JointType::Fixed;
        else if (type == "revolute")
            j.type = JointType::Revolute;
        else if (type == "continuous")
            j.type = JointType::Continuous;
        else if (type == "prismatic")
            j.type = JointType::Prismatic;
        else if (type == "planar" || type == "floating") {
            warn(e,
                 "joint '" + j.name + "': type '" + type + "' is not supported, treated as fixed");
            j.type = JointType::Fixed;
        } else {
            error(e, "joint '" + j.name + "' has unknown type '" + type +
                         "' (expected fixed, revolute, continuous or prismatic)");
        }
        const XMLElement* p = e->FirstChildElement("parent");
        const XMLElement* c = e->FirstChildElement("child");
        if (!p || attr(p, "link").empty())
            error(e, "joint '" + j.name + "' needs <parent link=...>");
        else
            j.parent = attr(p, "link");
        if (!c || attr(c, "link").empty())
            error(e, "joint '" + j.name + "' needs <child link=...>");
        else
            j.child = attr(c, "link");
        j.parent_T_joint = origin(e);
        if (const XMLElement* a = e->FirstChildElement("axis")) {
            Eigen::Vector3d axis;
            if (numbers(a, "xyz", axis.data(), 3, true)) {
                if (axis.norm() < 1e-12)
                    error(a, "joint '" + j.name + "' has a zero axis");
                else
                    j.axis = axis.normalized();
            }
        }
        const XMLElement* lim = e->FirstChildElement("limit");
        if (lim) {
            numbers(lim, "lower", &j.lower, 1, false);
            numbers(lim, "upper", &j.upper, 1, false);
            numbers(lim, "velocity", &j.velocity, 1, false);
            numbers(lim, "effort", &j.effort, 1, false);
            if (j.velocity < 0) error(lim, "joint '" + j.name + "' has a negative velocity limit");
        }
        if (j.type == JointType::Revolute || j.type == JointType::Prismatic) {
            if (!lim)
                error(e, "joint '" + j.name + "' (" + type + ") needs a <limit>");
            else if (j.lower > j.upper)
                error(lim, "joint '" + j.name + "' has lower limit above upper limit");
        }
        if (const XMLElement* m = e->FirstChildElement("mimic"))
            warn(m, "joint '" + j.name + "': <mimic> is not supported, the joint moves freely");
        for (const XMLElement* x = e->FirstChildElement(); x; x = x->NextSiblingElement()) {
            const std::string_view tag = x->Name();
            if (tag != "parent" && tag != "child" && tag != "origin" && tag != "axis" &&
                tag != "limit" && tag != "mimic" && tag != "dynamics" && tag != "calibration" &&
                tag != "safety_controller")
                warn(x, "ignoring unsupported element <" + std::string(tag) + "> in joint '" +
                            j.name + "'");
        }
        robot_.joints.push_back(std::move(j));
    }

    void checkTree(const XMLElement* root) {
        std::map<std::string, int> linkLine;
        for (const auto& l : robot_.links) {
            if (l.name.empty()) continue;
            if (!linkLine.emplace(l.name, l.line).second)
                errors_.push_back(
                    core::badInput("duplicate link name '" + l.name + "'", {file_, l.line, 0}));
        }
        std::set<std::string> jointNames;
        std::map<std::string, std::string> parentOf;
        for (const auto& j : robot_.joints) {
            const core::SourceLocation at{file_, j.line, 0};
            if (!j.name.empty() && !jointNames.insert(j.name).second)
                errors_.push_back(core::badInput("duplicate joint name '" + j.name + "'", at));
            if (j.parent.empty() || j.child.empty()) continue;
            if (!linkLine.contains(j.parent))
                errors_.push_back(core::badInput(
                    "joint '" + j.name + "' names unknown parent link '" + j.parent + "'", at));
            if (!linkLine.contains(j.child))
                errors_.push_back(core::badInput(
                    "joint '" + j.name + "' names unknown child link '" + j.child + "'", at));
            if (j.parent == j.child)
                errors_.push_back(core::badInput(
                    "joint '" + j.name + "' connects link '" + j.child + "' to itself", at));
            else if (!parentOf.emplace(j.child, j.parent).second)
                errors_.push_back(core::badInput(
                    "link '" + j.child + "' is the child of more than one joint", at));
        }
        if (robot_.links.empty()) {
            errors_.push_back(
                core::badInput("the robot has no links", {file_, root->GetLineNum(), 0}));
            return;
        }
        if (!errors_.empty()) return;
        int roots = 0;
        for (const auto& l : robot_.links) {
            if (parentOf.contains(l.name)) continue;
            ++roots;
            if (roots == 2)
                errors_.push_back(
                    core::badInput("more than one root link ('" + l.name + "' has no parent joint)",
                                   {file_, l.line, 0}));
        }
        if (roots == 0) {
            errors_.push_back(core::badInput("the joints form a cycle (no root link)",
                                             {file_, root->GetLineNum(), 0}));
            return;
        }
        // A cycle not through the root: walking up from some link never ends at the root.
        for (const auto& l : robot_.links) {
            std::string cur = l.name;
            std::size_t steps = 0;
            while (parentOf.contains(cur) && steps <= robot_.links.size()) {
                cur = parentOf[cur];
                ++steps;
            }
            if (steps > robot_.links.size()) {
                errors_.push_back(core::badInput(
                    "the joints form a cycle through link '" + l.name + "'", {file_, l.line, 0}));
                return;
            }
        }
    }

    std::string file_;
    const core::LogSink& log_;
    UrdfRobot robot_;
    std::vector<Error> errors_;
    std::map<std::string, Eigen::Vector4d> materials_;
};

} // namespace

Result<UrdfRobot> parseUrdf(std::string_view text, const std::string& fileName,
                            const core::LogSink& log) {
    if (text.size() > kMaxUrdfBytes)
        return core::fail(core::badInput("URDF larger than 16 MiB", {fileName, 0, 0}));
    Parser parser(fileName, log);
    return parser.run(text);
}

Result<UrdfRobot> loadUrdf(const std::string& path, const core::LogSink& log) {
    auto text = core::readTextFile(path, kMaxUrdfBytes);
    if (!text) return core::fail(std::move(text.error()));
    return parseUrdf(*text, path, log);
}

} // namespace ts::robot
