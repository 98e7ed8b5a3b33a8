// SPDX-License-Identifier: Apache-2.0
#include "robot/urdf.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "core/text_file.h"
#include "robot/package_path.h"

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
    case JointType::Planar: return "planar";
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

// ---------------------------------------------------------------------------------------
// console_bridge: urdfdom reports through it. One process-wide handler routes the messages
// of the thread that is parsing into that parse's list; other threads' messages (and any
// other console_bridge user's) go to the handler that was installed before.

class CaptureHandler final : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
             int line) override {
        if (current_ != nullptr) {
            if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
                current_->push_back({level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR, text});
            return;
        }
        if (previous_ != nullptr) previous_->log(text, level, filename, line);
    }
    struct Message {
        bool error = false;
        std::string text;
    };
    static thread_local std::vector<Message>* current_;
    console_bridge::OutputHandler* previous_ = nullptr;
};
thread_local std::vector<CaptureHandler::Message>* CaptureHandler::current_ = nullptr;

class ConsoleCapture {
public:
    ConsoleCapture() {
        // Never destroyed: console_bridge keeps the pointer until the process ends.
        static CaptureHandler* handler = new CaptureHandler;
        static std::once_flag once;
        std::call_once(once, [] {
            handler->previous_ = console_bridge::getOutputHandler();
            console_bridge::useOutputHandler(handler);
        });
        CaptureHandler::current_ = &messages;
    }
    ~ConsoleCapture() { CaptureHandler::current_ = nullptr; }
    ConsoleCapture(const ConsoleCapture&) = delete;
    ConsoleCapture& operator=(const ConsoleCapture&) = delete;
    std::vector<CaptureHandler::Message> messages;
};

// ---------------------------------------------------------------------------------------

std::string attr(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? std::string(v) : std::string();
}

// Whitespace-separated tokens parsed as numbers; nullopt for a token that is not one.
std::vector<std::optional<double>> tokens(const char* v) {
    std::vector<std::optional<double>> out;
    const char* p = v;
    const char* end = v + std::strlen(v);
    while (p < end) {
        while (p < end && std::isspace(static_cast<unsigned char>(*p)))
            ++p;
        if (p == end) break;
        const char* start = p;
        while (p < end && !std::isspace(static_cast<unsigned char>(*p)))
            ++p;
        const char* s = start;
        if (*s == '+') ++s;
        double x = 0;
        auto [next, ec] = std::from_chars(s, p, x);
        if (ec == std::errc() && next == p)
            out.emplace_back(x);
        else if (ec == std::errc::result_out_of_range)
            out.emplace_back(HUGE_VAL);
        else
            out.emplace_back(std::nullopt);
    }
    return out;
}

struct GeometryInfo {
    int line = 0;
    bool capsule = false;
    std::optional<Eigen::Vector3d> rpy; // as written, when it reads as three numbers
};

struct LinkInfo {
    int line = 0;
    std::vector<GeometryInfo> visuals, collisions; // the elements urdfdom is given
};

struct JointInfo {
    std::string name, type, parent, child;
    int line = 0;
    int axisLine = 0;
    std::optional<Eigen::Vector3d> rpy;
};

class Loader {
public:
    Loader(std::string fileName, const UrdfOptions& options, const core::LogSink& log)
        : file_(std::move(fileName)), options_(options), log_(log) {
        if (!file_.empty() && file_.front() != '<') {
            std::error_code ec;
            const auto absolute = std::filesystem::absolute(file_, ec);
            folder_ = (ec ? std::filesystem::path(file_) : absolute)
                          .lexically_normal()
                          .parent_path()
                          .string();
            if (folder_.empty()) folder_ = ".";
        }
    }

    Result<UrdfRobot> run(std::string_view text) {
        if (text.find('\0') != std::string_view::npos)
            return core::fail(core::badInput("the URDF contains a NUL byte", {file_, 0, 0}));
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
            const char* what = doc.ErrorStr();
            return core::fail(
                core::badInput(std::string("malformed XML: ") + (what ? what : "parse error"),
                               {file_, doc.ErrorLineNum(), 0}));
        }
        XMLElement* root = doc.RootElement();
        if (!root || std::string_view(root->Name()) != "robot")
            return core::fail(core::badInput("the root element must be <robot>",
                                             {file_, root ? root->GetLineNum() : 1, 0}));
        robot_.sourceFile = file_;
        robot_.name = attr(root, "name");
        if (robot_.name.empty()) error(root, "<robot> needs a name attribute");

        prepare(root);
        checkTree(root);
        if (!errors_.empty()) return firstError();

        tinyxml2::XMLPrinter printer;
        doc.Print(&printer);
        urdf::ModelInterfaceSharedPtr model;
        std::vector<CaptureHandler::Message> messages;
        {
            ConsoleCapture capture;
            try {
                model = urdf::parseURDF(std::string(printer.CStr()));
            } catch (const std::exception& e) {
                capture.messages.push_back({true, e.what()});
                model.reset();
            }
            messages = std::move(capture.messages);
        }
        if (!model) return urdfdomError(messages);
        for (const auto& m : messages) {
            warn(0, "urdfdom: " + m.text);
            if (m.error) lastUrdfdomError_ += (lastUrdfdomError_.empty() ? "" : "; ") + m.text;
        }

        convert(*model);
        if (!errors_.empty()) return firstError();
        if (options_.meshes != MeshCheck::Skip) resolveMeshes();
        if (!errors_.empty()) return firstError();
        return std::move(robot_);
    }

private:
    core::SourceLocation at(int line) const { return {file_, line, 0}; }
    void error(const XMLElement* e, std::string message) {
        error(e ? e->GetLineNum() : 0, message);
    }
    void error(int line, std::string message) {
        errors_.push_back(core::badInput(std::move(message), at(line)));
    }
    void warn(int line, const std::string& message) {
        std::string w = line > 0 ? at(line).toString() + ": " + message : file_ + ": " + message;
        log_.warning(w);
        robot_.warnings.push_back(std::move(w));
    }

    Result<UrdfRobot> firstError() {
        Error first = errors_.front();
        if (errors_.size() > 1)
            first.message += " (and " + std::to_string(errors_.size() - 1) + " more problem" +
                             (errors_.size() > 2 ? "s" : "") + ")";
        return core::fail(std::move(first));
    }

    // urdfdom refused the file: its messages, at the line of the first joint or link they name.
    Result<UrdfRobot> urdfdomError(const std::vector<CaptureHandler::Message>& messages) {
        std::string text;
        int line = 0;
        for (const auto& m : messages) {
            if (!m.error) continue;
            text += (text.empty() ? "" : "; ") + m.text;
            if (line == 0) line = lineNamedIn(m.text);
        }
        if (text.empty()) text = "no message";
        return core::fail(core::badInput("urdfdom could not read the URDF: " + text, at(line)));
    }

    int lineNamedIn(const std::string& message) const {
        for (const auto& j : jointInfo_)
            if (!j.name.empty() && (message.find("[" + j.name + "]") != std::string::npos ||
                                    message.find("'" + j.name + "'") != std::string::npos))
                return j.line;
        for (const auto& [name, info] : linkInfo_)
            if (message.find("[" + name + "]") != std::string::npos ||
                message.find("'" + name + "'") != std::string::npos)
                return info.line;
        return 0;
    }

    // Numbers urdfdom would take as they are: NaN, infinities and huge values.
    void checkNumbers(const XMLElement* e, std::initializer_list<const char*> names) {
        for (const char* name : names) {
            const char* v = e->Attribute(name);
            if (!v) continue;
            for (const auto& t : tokens(v)) {
                if (!t) continue;
                if (!std::isfinite(*t) || std::abs(*t) > kMaxUrdfMagnitude) {
                    error(e, "attribute '" + std::string(name) + "' of <" + e->Name() + "> is \"" +
                                 v + "\": numbers must be finite and at most " +
                                 std::to_string(int(kMaxUrdfMagnitude)) + " in magnitude");
                    break;
                }
            }
        }
    }

    static std::optional<Eigen::Vector3d> rpyOf(const XMLElement* owner) {
        const XMLElement* o = owner->FirstChildElement("origin");
        if (!o) return Eigen::Vector3d::Zero();
        const char* v = o->Attribute("rpy");
        if (!v) return Eigen::Vector3d::Zero();
        const auto t = tokens(v);
        if (t.size() != 3 || !t[0] || !t[1] || !t[2]) return std::nullopt;
        return Eigen::Vector3d(*t[0], *t[1], *t[2]);
    }

    // One pass over the document: line numbers, document order, the checks urdfdom does not
    // make, and the edits that keep urdfdom from dropping what it cannot read.
    void prepare(XMLElement* root) {
        for (XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string_view tag = e->Name();
            if (tag == "link")
                prepareLink(e);
            else if (tag == "joint")
                prepareJoint(e);
            else if (tag == "material") {
                if (const XMLElement* c = e->FirstChildElement("color")) checkNumbers(c, {"rgba"});
            } else if (tag == "transmission" || tag == "gazebo" || tag == "ros2_control")
                continue; // simulation and control metadata: irrelevant to kinematics
            else
                warn(e->GetLineNum(), "ignoring unsupported element <" + std::string(tag) + ">");
        }
        if (linkOrder_.empty()) error(root, "the robot has no links");
    }

    void prepareLink(XMLElement* e) {
        const std::string name = attr(e, "name");
        if (name.empty()) {
            error(e, "<link> needs a name attribute");
            return;
        }
        LinkInfo info;
        info.line = e->GetLineNum();
        // urdfdom stops reading a link at its first unreadable element and keeps the link
        // without the rest; inertials are of no use here, so they cannot cost geometry.
        while (XMLElement* in = e->FirstChildElement("inertial"))
            e->DeleteChild(in);
        for (XMLElement* c = e->FirstChildElement(); c;) {
            XMLElement* next = c->NextSiblingElement();
            const std::string_view tag = c->Name();
            const bool visual = tag == "visual";
            if (visual || tag == "collision") {
                GeometryInfo g;
                g.line = c->GetLineNum();
                g.rpy = rpyOf(c);
                if (const XMLElement* o = c->FirstChildElement("origin"))
                    checkNumbers(o, {"xyz", "rpy"});
                bool keep = true;
                if (XMLElement* geom = c->FirstChildElement("geometry")) {
                    if (XMLElement* s = geom->FirstChildElement()) {
                        const std::string_view shape = s->Name();
                        checkNumbers(s, {"size", "radius", "length", "scale"});
                        if (shape == "capsule") {
                            // Our extension: urdfdom reads it as a cylinder, we make it a capsule.
                            s->SetName("cylinder");
                            g.capsule = true;
                        } else if (shape != "box" && shape != "cylinder" && shape != "sphere" &&
                                   shape != "mesh") {
                            warn(s->GetLineNum(), "ignoring unsupported geometry <" +
                                                      std::string(shape) + "> in link '" + name +
                                                      "'");
                            keep = false;
                        }
                    }
                }
                if (const XMLElement* m = c->FirstChildElement("material"))
                    if (const XMLElement* col = m->FirstChildElement("color"))
                        checkNumbers(col, {"rgba"});
                if (keep)
                    (visual ? info.visuals : info.collisions).push_back(g);
                else
                    e->DeleteChild(c);
            } else {
                warn(c->GetLineNum(), "ignoring unsupported element <" + std::string(tag) +
                                          "> in link '" + name + "'");
            }
            c = next;
        }
        if (!linkInfo_.emplace(name, info).second) {
            error(e, "duplicate link name '" + name + "'");
            return;
        }
        linkOrder_.push_back(name);
    }

    void prepareJoint(XMLElement* e) {
        JointInfo j;
        j.name = attr(e, "name");
        j.line = e->GetLineNum();
        j.type = attr(e, "type");
        if (j.name.empty()) error(e, "<joint> needs a name attribute");
        if (j.type == "floating")
            error(e, "joint '" + j.name +
                         "' is floating (6 degrees of freedom), which the planner cannot move: "
                         "make it fixed, or planar for a mobile base");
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
        j.rpy = rpyOf(e);
        if (const XMLElement* o = e->FirstChildElement("origin")) checkNumbers(o, {"xyz", "rpy"});
        if (const XMLElement* a = e->FirstChildElement("axis")) {
            j.axisLine = a->GetLineNum();
            checkNumbers(a, {"xyz"});
        }
        if (const XMLElement* lim = e->FirstChildElement("limit")) {
            checkNumbers(lim, {"lower", "upper", "velocity"});
            for (const char* name : {"effort"}) {
                const char* v = lim->Attribute(name);
                if (!v) continue;
                for (const auto& t : tokens(v))
                    if (t && !std::isfinite(*t))
                        error(lim, "joint '" + j.name + "': effort is not finite");
            }
            const char* lo = lim->Attribute("lower");
            const char* hi = lim->Attribute("upper");
            if (lo && hi && (j.type == "revolute" || j.type == "prismatic")) {
                const auto l = tokens(lo), u = tokens(hi);
                if (l.size() == 1 && u.size() == 1 && l[0] && u[0] && *l[0] > *u[0])
                    error(lim, "joint '" + j.name + "' has lower limit above upper limit");
            }
            if (const char* v = lim->Attribute("velocity")) {
                const auto t = tokens(v);
                if (t.size() == 1 && t[0] && *t[0] < 0)
                    error(lim, "joint '" + j.name + "' has a negative velocity limit");
            }
        }
        if (const XMLElement* m = e->FirstChildElement("mimic"))
            checkNumbers(m, {"multiplier", "offset"});
        if (!j.name.empty()) {
            if (!jointIndex_.emplace(j.name, int(jointInfo_.size())).second)
                error(e, "duplicate joint name '" + j.name + "'");
        }
        jointInfo_.push_back(std::move(j));
    }

    void checkTree(const XMLElement* root) {
        std::map<std::string, std::string> parentOf;
        for (const auto& j : jointInfo_) {
            if (j.parent.empty() || j.child.empty()) continue;
            if (!linkInfo_.contains(j.parent))
                error(j.line,
                      "joint '" + j.name + "' names unknown parent link '" + j.parent + "'");
            if (!linkInfo_.contains(j.child))
                error(j.line, "joint '" + j.name + "' names unknown child link '" + j.child + "'");
            if (j.parent == j.child)
                error(j.line, "joint '" + j.name + "' connects link '" + j.child + "' to itself");
            else if (!parentOf.emplace(j.child, j.parent).second)
                error(j.line, "link '" + j.child + "' is the child of more than one joint");
        }
        if (!errors_.empty() || linkOrder_.empty()) return;
        int roots = 0;
        for (const auto& l : linkOrder_) {
            if (parentOf.contains(l)) continue;
            if (++roots == 2)
                error(linkInfo_[l].line,
                      "more than one root link ('" + l + "' has no parent joint)");
        }
        if (roots == 0) {
            error(root, "the joints form a cycle (no root link)");
            return;
        }
        // A cycle away from the root (urdfdom accepts it): walking up never reaches a root.
        std::map<std::string, int> state; // 1 on the current walk, 2 known to reach the root
        for (const auto& l : linkOrder_) {
            std::vector<std::string> walk;
            std::string cur = l;
            while (true) {
                const int s = state[cur];
                if (s == 2) break;
                if (s == 1) {
                    error(linkInfo_[cur].line,
                          "the joints form a cycle through link '" + cur + "'");
                    return;
                }
                state[cur] = 1;
                walk.push_back(cur);
                auto it = parentOf.find(cur);
                if (it == parentOf.end()) break;
                cur = it->second;
            }
            for (const auto& w : walk)
                state[w] = 2;
        }
    }

    // ---------------------------------------------------------------------------------

    static Eigen::Vector3d vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

    static Eigen::Isometry3d pose(const urdf::Pose& p, const std::optional<Eigen::Vector3d>& rpy) {
        // The rotation from the rpy as written (the previous reader's arithmetic, so FK is
        // unchanged to the bit); urdfdom's quaternion when the text did not read as numbers.
        if (rpy) return poseFromXyzRpy(vec(p.position), *rpy);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                         .normalized()
                         .toRotationMatrix();
        T.translation() = vec(p.position);
        return T;
    }

    std::optional<Geometry> geometry(const urdf::GeometrySharedPtr& g, bool capsule,
                                     const std::string& link, int line) {
        if (!g) return std::nullopt;
        if (const auto b = std::dynamic_pointer_cast<urdf::Box>(g)) {
            Box out{vec(b->dim)};
            if ((out.size.array() < 0).any())
                error(line, "link '" + link + "': box size must be non-negative");
            return out;
        }
        if (const auto c = std::dynamic_pointer_cast<urdf::Cylinder>(g)) {
            if (c->radius <= 0 || c->length < 0)
                error(line, "link '" + link + "': " + (capsule ? "capsule" : "cylinder") +
                                " needs a positive radius and a non-negative length");
            if (capsule) return Capsule{c->radius, c->length};
            return Cylinder{c->radius, c->length};
        }
        if (const auto s = std::dynamic_pointer_cast<urdf::Sphere>(g)) {
            if (s->radius <= 0) error(line, "link '" + link + "': sphere radius must be positive");
            return Sphere{s->radius};
        }
        if (const auto m = std::dynamic_pointer_cast<urdf::Mesh>(g)) {
            Mesh out;
            out.filename = m->filename;
            out.scale = vec(m->scale);
            if (out.filename.empty()) error(line, "link '" + link + "': <mesh> needs a filename");
            if ((out.scale.array() == 0).any())
                error(line, "link '" + link + "': mesh scale has a zero factor");
            return out;
        }
        return std::nullopt;
    }

    template <typename Element>
    void convertElements(const std::vector<std::shared_ptr<Element>>& got,
                         const std::vector<GeometryInfo>& expected, const std::string& link,
                         const char* kind, std::vector<GeometryElement>& out) {
        if (got.size() < expected.size()) {
            // urdfdom logged why and kept the link without this element and the ones after.
            error(expected[got.size()].line,
                  "link '" + link + "': urdfdom could not read this <" + kind + ">" +
                      (lastUrdfdomError_.empty() ? "" : " (" + lastUrdfdomError_ + ")"));
            return;
        }
        for (std::size_t i = 0; i < got.size(); ++i) {
            const auto& el = got[i];
            if (!el) continue;
            const GeometryInfo& info = expected[std::min(i, expected.size() - 1)];
            auto geom = geometry(el->geometry, info.capsule, link, info.line);
            if (!geom) continue;
            GeometryElement g;
            g.name = el->name;
            g.link_T_geometry = pose(el->origin, info.rpy);
            g.geometry = std::move(*geom);
            if constexpr (std::is_same_v<Element, urdf::Visual>) {
                if (el->material) {
                    const auto& c = el->material->color;
                    const bool untouched = c.r == 0 && c.g == 0 && c.b == 0 && c.a == 1;
                    if (el->material->texture_filename.empty() || !untouched)
                        g.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
                }
            }
            out.push_back(std::move(g));
        }
    }

    void convert(const urdf::ModelInterface& model) {
        robot_.name = model.name_;
        for (const auto& name : linkOrder_) {
            auto it = model.links_.find(name);
            if (it == model.links_.end() || !it->second) {
                error(linkInfo_[name].line, "urdfdom dropped link '" + name + "'");
                continue;
            }
            const urdf::Link& l = *it->second;
            const LinkInfo& info = linkInfo_[name];
            UrdfLink link;
            link.name = name;
            link.line = info.line;
            convertElements(l.visual_array, info.visuals, name, "visual", link.visuals);
            convertElements(l.collision_array, info.collisions, name, "collision", link.collisions);
            robot_.links.push_back(std::move(link));
        }
        for (const auto& info : jointInfo_) {
            auto it = model.joints_.find(info.name);
            if (it == model.joints_.end() || !it->second) {
                error(info.line, "urdfdom dropped joint '" + info.name + "'");
                continue;
            }
            const urdf::Joint& u = *it->second;
            UrdfJoint j;
            j.name = u.name;
            j.line = info.line;
            j.parent = u.parent_link_name;
            j.child = u.child_link_name;
            j.parent_T_joint = pose(u.parent_to_joint_origin_transform, info.rpy);
            switch (u.type) {
            case urdf::Joint::REVOLUTE: j.type = JointType::Revolute; break;
            case urdf::Joint::CONTINUOUS: j.type = JointType::Continuous; break;
            case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
            case urdf::Joint::PLANAR: j.type = JointType::Planar; break;
            case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
            default:
                error(info.line, "joint '" + info.name + "' has a type the planner cannot use");
                continue;
            }
            if (j.type != JointType::Fixed) {
                const Eigen::Vector3d axis = vec(u.axis);
                if (!(axis.norm() >= 1e-12)) {
                    error(info.axisLine ? info.axisLine : info.line,
                          "joint '" + j.name + "' has a zero axis");
                    continue;
                }
                j.axis = axis.normalized();
            }
            if (u.limits) {
                j.lower = u.limits->lower;
                j.upper = u.limits->upper;
                j.velocity = u.limits->velocity;
                j.effort = u.limits->effort;
            }
            if (u.mimic) {
                if (!jointIndex_.contains(u.mimic->joint_name)) {
                    error(info.line, "joint '" + j.name + "' mimics unknown joint '" +
                                         u.mimic->joint_name + "'");
                    continue;
                }
                j.mimic = Mimic{u.mimic->joint_name, u.mimic->multiplier, u.mimic->offset};
            }
            robot_.joints.push_back(std::move(j));
        }
    }

    void resolveMeshes() {
        PackageResolver resolver(options_.useEnvironment
                                     ? PackageSearch::fromEnvironment(options_.packagePath)
                                     : PackageSearch{options_.packagePath, {}, {}});
        geometry::MeshLimits limits = options_.meshLimits;
        const double maxExtent = limits.maxExtent;
        limits.maxExtent = std::numeric_limits<double>::infinity(); // checked after scaling
        std::map<std::string, std::shared_ptr<const geometry::TriangleMesh>> loaded;
        for (auto& link : robot_.links) {
            const LinkInfo& info = linkInfo_[link.name];
            for (int kind = 0; kind < 2; ++kind) {
                auto& elements = kind == 0 ? link.visuals : link.collisions;
                const auto& lines = kind == 0 ? info.visuals : info.collisions;
                for (std::size_t i = 0; i < elements.size(); ++i) {
                    auto* mesh = std::get_if<Mesh>(&elements[i].geometry);
                    if (!mesh) continue;
                    const int line = i < lines.size() ? lines[i].line : link.line;
                    const std::string what = "link '" + link.name + "': mesh ";
                    auto path = resolver.resolve(mesh->filename, folder_);
                    if (!path) {
                        error(line, what + path.error().message);
                        continue;
                    }
                    mesh->path = *path;
                    if (options_.meshes != MeshCheck::Load) continue;
                    auto it = loaded.find(*path);
                    if (it == loaded.end()) {
                        auto data = geometry::importMesh(*path, 1.0, limits);
                        if (!data) {
                            error(line, what + "'" + mesh->filename + "' (" + *path +
                                            "): " + data.error().message);
                            continue;
                        }
                        it = loaded.emplace(*path, *data).first;
                    }
                    const geometry::Aabb box = it->second->bounds();
                    const Eigen::Vector3d extent =
                        (box.max - box.min).cwiseProduct(mesh->scale.cwiseAbs());
                    if (!(extent.maxCoeff() <= maxExtent)) {
                        error(line, what + "'" + mesh->filename + "' is " +
                                        std::to_string(extent.maxCoeff()) +
                                        " m across after scaling (limit " +
                                        std::to_string(maxExtent) + " m)");
                        continue;
                    }
                    mesh->data = it->second;
                }
            }
        }
    }

    std::string file_;
    std::string folder_;
    const UrdfOptions& options_;
    const core::LogSink& log_;
    UrdfRobot robot_;
    std::vector<Error> errors_;
    std::map<std::string, LinkInfo> linkInfo_;
    std::vector<std::string> linkOrder_;
    std::vector<JointInfo> jointInfo_;
    std::map<std::string, int> jointIndex_;
    std::string lastUrdfdomError_;
};

} // namespace

Result<UrdfRobot> parseUrdf(std::string_view text, const std::string& fileName,
                            const UrdfOptions& options, const core::LogSink& log) {
    if (text.size() > kMaxUrdfBytes)
        return core::fail(core::badInput("URDF larger than 16 MiB", {fileName, 0, 0}));
    Loader loader(fileName, options, log);
    return loader.run(text);
}

Result<UrdfRobot> parseUrdf(std::string_view text, const std::string& fileName,
                            const core::LogSink& log) {
    return parseUrdf(text, fileName, UrdfOptions{}, log);
}

Result<UrdfRobot> loadUrdf(const std::string& path, const UrdfOptions& options,
                           const core::LogSink& log) {
    auto text = core::readTextFile(path, kMaxUrdfBytes);
    if (!text) return core::fail(std::move(text.error()));
    return parseUrdf(*text, path, options, log);
}

Result<UrdfRobot> loadUrdf(const std::string& path, const core::LogSink& log) {
    return loadUrdf(path, UrdfOptions{}, log);
}

} // namespace ts::robot
