// SPDX-License-Identifier: Apache-2.0
#include "robot/srdf.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>

#include <tinyxml2.h>

#include "core/text_file.h"

namespace ts::robot {

using core::Error;
using core::Result;
using tinyxml2::XMLElement;

namespace {

constexpr std::size_t kMaxSrdfBytes = 16u << 20;

std::string attr(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? std::string(v) : std::string();
}

std::optional<std::vector<double>> numbers(const char* v) {
    std::vector<double> out;
    const char* p = v;
    const char* end = v + std::strlen(v);
    while (p < end) {
        while (p < end && std::isspace(static_cast<unsigned char>(*p)))
            ++p;
        if (p == end) break;
        if (*p == '+') ++p;
        double x = 0;
        auto [next, ec] = std::from_chars(p, end, x);
        if (ec != std::errc() || !std::isfinite(x) ||
            (next < end && !std::isspace(static_cast<unsigned char>(*next))))
            return std::nullopt;
        out.push_back(x);
        p = next;
    }
    if (out.empty()) return std::nullopt;
    return out;
}

class Parser {
public:
    Parser(std::string file, const core::LogSink& log) : file_(std::move(file)), log_(log) {}

    Result<Srdf> run(std::string_view text) {
        if (text.find('\0') != std::string_view::npos)
            return core::fail(core::badInput("the SRDF contains a NUL byte", {file_, 0, 0}));
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
            const char* what = doc.ErrorStr();
            return core::fail(
                core::badInput(std::string("malformed XML: ") + (what ? what : "parse error"),
                               {file_, doc.ErrorLineNum(), 0}));
        }
        const XMLElement* root = doc.RootElement();
        if (!root || std::string_view(root->Name()) != "robot")
            return core::fail(core::badInput("the root element of an SRDF must be <robot>",
                                             {file_, root ? root->GetLineNum() : 1, 0}));
        srdf_.sourceFile = file_;
        srdf_.robotName = attr(root, "name");
        for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string_view tag = e->Name();
            if (tag == "group")
                group(e);
            else if (tag == "group_state")
                groupState(e);
            else if (tag == "end_effector")
                endEffector(e);
            else if (tag == "virtual_joint")
                virtualJoint(e);
            else if (tag == "passive_joint")
                srdf_.passiveJoints.push_back(required(e, "name"));
            else if (tag == "disable_collisions" || tag == "enable_collisions") {
                SrdfLinkPair p{required(e, "link1"), required(e, "link2"), attr(e, "reason"),
                               e->GetLineNum()};
                (tag == "disable_collisions" ? srdf_.disabledCollisions : srdf_.enabledCollisions)
                    .push_back(std::move(p));
            } else if (tag == "disable_default_collisions")
                srdf_.defaultDisabledLinks.push_back(required(e, "link"));
            else if (tag == "link_sphere_approximation")
                continue; // MoveIt's sphere model for distance fields: not used
            else
                warn(e, "ignoring unsupported element <" + std::string(tag) + ">");
        }
        checkReferences();
        if (!errors_.empty()) {
            Error first = errors_.front();
            if (errors_.size() > 1)
                first.message += " (and " + std::to_string(errors_.size() - 1) + " more problem" +
                                 (errors_.size() > 2 ? "s" : "") + ")";
            return core::fail(std::move(first));
        }
        return std::move(srdf_);
    }

private:
    void error(int line, std::string message) {
        errors_.push_back(core::badInput(std::move(message), {file_, line, 0}));
    }
    void warn(const XMLElement* e, const std::string& message) {
        std::string w = core::SourceLocation{file_, e->GetLineNum(), 0}.toString() + ": " + message;
        log_.warning(w);
        srdf_.warnings.push_back(std::move(w));
    }
    std::string required(const XMLElement* e, const char* name) {
        std::string v = attr(e, name);
        if (v.empty())
            error(e->GetLineNum(),
                  "<" + std::string(e->Name()) + "> needs attribute '" + name + "'");
        return v;
    }

    void group(const XMLElement* e) {
        SrdfGroup g;
        g.name = required(e, "name");
        g.line = e->GetLineNum();
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string_view tag = c->Name();
            if (tag == "joint")
                g.joints.push_back(required(c, "name"));
            else if (tag == "link")
                g.links.push_back(required(c, "name"));
            else if (tag == "chain")
                g.chains.push_back(
                    {required(c, "base_link"), required(c, "tip_link"), c->GetLineNum()});
            else if (tag == "group")
                g.subgroups.push_back(required(c, "name"));
            else
                warn(c, "ignoring unsupported element <" + std::string(tag) + "> in group '" +
                            g.name + "'");
        }
        srdf_.groups.push_back(std::move(g));
    }

    void groupState(const XMLElement* e) {
        SrdfGroupState s;
        s.name = required(e, "name");
        s.group = required(e, "group");
        s.line = e->GetLineNum();
        for (const XMLElement* j = e->FirstChildElement("joint"); j;
             j = j->NextSiblingElement("joint")) {
            const std::string name = required(j, "name");
            const char* v = j->Attribute("value");
            if (!v) {
                error(j->GetLineNum(), "<joint> in group state '" + s.name + "' needs a value");
                continue;
            }
            auto values = numbers(v);
            if (!values) {
                error(j->GetLineNum(), "joint '" + name + "' in group state '" + s.name +
                                           "': value \"" + v +
                                           "\" is not a list of finite numbers");
                continue;
            }
            s.values.emplace_back(name, std::move(*values));
        }
        srdf_.groupStates.push_back(std::move(s));
    }

    void endEffector(const XMLElement* e) {
        srdf_.endEffectors.push_back({required(e, "name"), required(e, "parent_link"),
                                      required(e, "group"), attr(e, "parent_group"),
                                      e->GetLineNum()});
    }

    void virtualJoint(const XMLElement* e) {
        SrdfVirtualJoint v{required(e, "name"), required(e, "type"), required(e, "parent_frame"),
                           required(e, "child_link"), e->GetLineNum()};
        if (!v.type.empty() && v.type != "fixed" && v.type != "planar" && v.type != "floating")
            error(v.line, "virtual joint '" + v.name + "' has unknown type '" + v.type +
                              "' (expected fixed, planar or floating)");
        srdf_.virtualJoints.push_back(std::move(v));
    }

    void checkReferences() {
        std::map<std::string, const SrdfGroup*> byName;
        for (const auto& g : srdf_.groups)
            if (!g.name.empty() && !byName.emplace(g.name, &g).second)
                error(g.line, "duplicate group name '" + g.name + "'");
        auto known = [&](const std::string& name) { return name.empty() || byName.contains(name); };
        for (const auto& g : srdf_.groups)
            for (const auto& sub : g.subgroups)
                if (!known(sub))
                    error(g.line, "group '" + g.name + "' names unknown subgroup '" + sub + "'");
        for (const auto& s : srdf_.groupStates)
            if (!known(s.group))
                error(s.line, "group state '" + s.name + "' names unknown group '" + s.group + "'");
        for (const auto& ee : srdf_.endEffectors) {
            if (!known(ee.group))
                error(ee.line,
                      "end effector '" + ee.name + "' names unknown group '" + ee.group + "'");
            if (!known(ee.parentGroup))
                error(ee.line, "end effector '" + ee.name + "' names unknown parent group '" +
                                   ee.parentGroup + "'");
        }
        if (!errors_.empty()) return;
        // Subgroup cycles.
        std::map<std::string, int> state;
        std::function<bool(const SrdfGroup&)> visit = [&](const SrdfGroup& g) {
            int& s = state[g.name];
            if (s == 2) return true;
            if (s == 1) {
                error(g.line, "groups form a cycle through group '" + g.name + "'");
                return false;
            }
            s = 1;
            for (const auto& sub : g.subgroups)
                if (!visit(*byName[sub])) return false;
            state[g.name] = 2;
            return true;
        };
        for (const auto& g : srdf_.groups)
            if (!visit(g)) return;
    }

    std::string file_;
    const core::LogSink& log_;
    Srdf srdf_;
    std::vector<Error> errors_;
};

core::SourceLocation at(const Srdf& srdf, int line) {
    return {srdf.sourceFile, line, 0};
}

std::string closest(std::string_view name, std::vector<std::string> names) {
    // The three names sharing the longest prefix with `name`: enough to spot a typo.
    auto common = [&](const std::string& n) {
        std::size_t k = 0;
        while (k < n.size() && k < name.size() && n[k] == name[k])
            ++k;
        return k;
    };
    std::stable_sort(names.begin(), names.end(),
                     [&](const auto& a, const auto& b) { return common(a) > common(b); });
    std::string out;
    for (std::size_t i = 0; i < names.size() && i < 3; ++i)
        out += (i ? ", '" : "'") + names[i] + "'";
    return out.empty() ? "none" : out;
}

} // namespace

const SrdfGroup* Srdf::group(std::string_view name) const {
    for (const auto& g : groups)
        if (g.name == name) return &g;
    return nullptr;
}

Result<Srdf> parseSrdf(std::string_view text, const std::string& fileName,
                       const core::LogSink& log) {
    if (text.size() > kMaxSrdfBytes)
        return core::fail(core::badInput("SRDF larger than 16 MiB", {fileName, 0, 0}));
    Parser parser(fileName, log);
    return parser.run(text);
}

Result<Srdf> loadSrdf(const std::string& path, const core::LogSink& log) {
    auto text = core::readTextFile(path, kMaxSrdfBytes);
    if (!text) return core::fail(std::move(text.error()));
    return parseSrdf(*text, path, log);
}

Result<std::vector<std::string>> groupJoints(const Srdf& srdf, const UrdfRobot& urdf,
                                             std::string_view name) {
    std::map<std::string, int> jointIndex;
    std::map<std::string, int> parentJointOf; // child link -> urdf joint
    std::set<std::string> links;
    std::vector<std::string> jointNames, linkNames;
    for (const auto& l : urdf.links) {
        links.insert(l.name);
        linkNames.push_back(l.name);
    }
    for (std::size_t j = 0; j < urdf.joints.size(); ++j) {
        jointIndex[urdf.joints[j].name] = int(j);
        parentJointOf[urdf.joints[j].child] = int(j);
        jointNames.push_back(urdf.joints[j].name);
    }
    std::set<int> chosen;
    std::set<std::string> visited;
    std::function<core::Status(const SrdfGroup&)> collect =
        [&](const SrdfGroup& g) -> core::Status {
        if (!visited.insert(g.name).second) return {};
        const std::string in = "in group '" + g.name + "'";
        for (const auto& j : g.joints) {
            auto it = jointIndex.find(j);
            if (it == jointIndex.end())
                return core::fail(core::badInput("joint '" + j + "' is not in robot '" + urdf.name +
                                                     "' (closest: " + closest(j, jointNames) + ")",
                                                 at(srdf, g.line))
                                      .within(in));
            chosen.insert(it->second);
        }
        for (const auto& l : g.links) {
            if (!links.contains(l))
                return core::fail(core::badInput("link '" + l + "' is not in robot '" + urdf.name +
                                                     "' (closest: " + closest(l, linkNames) + ")",
                                                 at(srdf, g.line))
                                      .within(in));
            if (auto it = parentJointOf.find(l); it != parentJointOf.end())
                chosen.insert(it->second);
        }
        for (const auto& c : g.chains) {
            for (const auto* l : {&c.baseLink, &c.tipLink})
                if (!links.contains(*l))
                    return core::fail(
                        core::badInput("chain link '" + *l + "' is not in robot '" + urdf.name +
                                           "' (closest: " + closest(*l, linkNames) + ")",
                                       at(srdf, c.line))
                            .within(in));
            std::vector<int> path;
            std::string cur = c.tipLink;
            while (cur != c.baseLink) {
                auto it = parentJointOf.find(cur);
                if (it == parentJointOf.end() || path.size() > urdf.joints.size())
                    return core::fail(core::badInput("chain from '" + c.baseLink + "' to '" +
                                                         c.tipLink + "': '" + c.tipLink +
                                                         "' is not below '" + c.baseLink + "'",
                                                     at(srdf, c.line))
                                          .within(in));
                path.push_back(it->second);
                cur = urdf.joints[std::size_t(it->second)].parent;
            }
            chosen.insert(path.begin(), path.end());
        }
        for (const auto& sub : g.subgroups) {
            const SrdfGroup* s = srdf.group(sub);
            if (!s) return core::fail(core::notFound("no group '" + sub + "'").within(in));
            if (auto r = collect(*s); !r) return r;
        }
        return {};
    };
    const SrdfGroup* g = srdf.group(name);
    if (!g) {
        std::vector<std::string> names;
        for (const auto& gr : srdf.groups)
            names.push_back(gr.name);
        return core::fail(core::notFound("the SRDF " + srdf.sourceFile + " has no group '" +
                                         std::string(name) + "' (groups: " + closest(name, names) +
                                         ")"));
    }
    if (auto r = collect(*g); !r) return core::fail(std::move(r.error()));
    std::vector<std::string> out;
    for (int j : chosen) // std::set<int>: document order
        if (urdf.joints[std::size_t(j)].type != JointType::Fixed &&
            !urdf.joints[std::size_t(j)].mimic)
            out.push_back(urdf.joints[std::size_t(j)].name);
    return out;
}

Result<JointGroupNames> jointGroupNames(const Srdf& srdf, const UrdfRobot& urdf) {
    JointGroupNames names;
    std::vector<std::string> groups;
    for (const auto& g : srdf.groups)
        groups.push_back("'" + g.name + "'");
    std::string list;
    for (const auto& g : groups)
        list += (list.empty() ? "" : ", ") + g;
    if (list.empty()) list = "none";
    const std::string where = srdf.sourceFile;

    if (!srdf.group("arm"))
        return core::fail(core::notFound("the SRDF " + where +
                                         " has no group 'arm' (the planner moves that one; "
                                         "groups: " +
                                         list + ")"));
    auto arm = groupJoints(srdf, urdf, "arm");
    if (!arm) return core::fail(std::move(arm.error()));
    names.arm = *arm;

    if (srdf.group("torso")) {
        auto t = groupJoints(srdf, urdf, "torso");
        if (!t) return core::fail(std::move(t.error()));
        names.torso = *t;
    } else if (srdf.group("arm_torso")) {
        auto t = groupJoints(srdf, urdf, "arm_torso");
        if (!t) return core::fail(std::move(t.error()));
        for (const auto& j : *t)
            if (std::find(names.arm.begin(), names.arm.end(), j) == names.arm.end())
                names.torso.push_back(j);
    }

    const SrdfEndEffector* ee = nullptr;
    for (const auto& e : srdf.endEffectors)
        if (e.parentGroup == "arm" || e.parentGroup == "arm_torso") {
            ee = &e;
            break;
        }
    if (!ee && srdf.endEffectors.size() == 1) ee = &srdf.endEffectors.front();
    std::string gripperGroup;
    if (ee) {
        gripperGroup = ee->group;
        names.toolLink = ee->parentLink;
        if (std::none_of(urdf.links.begin(), urdf.links.end(),
                         [&](const UrdfLink& l) { return l.name == ee->parentLink; }))
            return core::fail(core::badInput("end effector '" + ee->name + "': parent link '" +
                                                 ee->parentLink + "' is not in robot '" +
                                                 urdf.name + "'",
                                             at(srdf, ee->line)));
    } else if (srdf.group("gripper")) {
        gripperGroup = "gripper";
    } else if (srdf.group("hand")) {
        gripperGroup = "hand";
    } else {
        return core::fail(core::notFound("the SRDF " + where +
                                         " has no end effector on the arm and no group "
                                         "'gripper' or 'hand' (groups: " +
                                         list + ")"));
    }
    auto gripper = groupJoints(srdf, urdf, gripperGroup);
    if (!gripper) return core::fail(std::move(gripper.error()));
    names.gripper = *gripper;

    if (srdf.group("head")) {
        auto h = groupJoints(srdf, urdf, "head");
        if (!h) return core::fail(std::move(h.error()));
        names.head = *h;
    }
    return names;
}

core::Status applySrdf(const Srdf& srdf, const UrdfRobot& urdf, ModelOptions& options,
                       const core::LogSink& log) {
    auto names = jointGroupNames(srdf, urdf);
    if (!names) return core::fail(std::move(names.error()));
    if (!srdf.robotName.empty() && srdf.robotName != urdf.name)
        log.warning(srdf.sourceFile + ": the SRDF is for robot '" + srdf.robotName +
                    "', the URDF is '" + urdf.name + "'");

    std::map<std::string, const UrdfJoint*> joints;
    std::vector<std::string> jointNames;
    for (const auto& j : urdf.joints) {
        joints[j.name] = &j;
        jointNames.push_back(j.name);
    }
    std::set<std::string> links;
    for (const auto& l : urdf.links)
        links.insert(l.name);

    // Named poses.
    std::set<std::string> taken;
    for (const auto& p : options.namedPoses)
        taken.insert(p.name);
    std::vector<NamedPose> poses;
    for (const auto& s : srdf.groupStates) {
        NamedPose p;
        p.description = "SRDF group state '" + s.name + "' of group '" + s.group + "'";
        for (const auto& [joint, values] : s.values) {
            auto it = joints.find(joint);
            if (it == joints.end())
                return core::fail(core::badInput(
                    "group state '" + s.name + "' names joint '" + joint + "', which robot '" +
                        urdf.name + "' does not have (closest: " + closest(joint, jointNames) + ")",
                    at(srdf, s.line)));
            const UrdfJoint& j = *it->second;
            // Fixed and mimic joints follow; planar values (x y theta) are the base's business.
            if (j.type == JointType::Fixed || j.type == JointType::Planar || j.mimic) continue;
            if (values.size() != 1)
                return core::fail(core::badInput("group state '" + s.name + "': joint '" + joint +
                                                     "' takes one value, got " +
                                                     std::to_string(values.size()),
                                                 at(srdf, s.line)));
            p.values[joint] = values.front();
        }
        for (std::string name : {s.group + "/" + s.name, s.name}) {
            if (!taken.insert(name).second) continue;
            p.name = name;
            poses.push_back(p);
        }
    }
    options.namedPoses.insert(options.namedPoses.end(), poses.begin(), poses.end());

    // Self-collision pairs: what the SRDF does not disable, among links with collision shapes.
    auto key = [](std::string a, std::string b) {
        if (b < a) std::swap(a, b);
        return std::pair{std::move(a), std::move(b)};
    };
    std::set<std::pair<std::string, std::string>> disabled, enabled;
    std::set<std::string> defaultOff;
    auto known = [&](const SrdfLinkPair& p, const char* what) {
        for (const auto* l : {&p.link1, &p.link2})
            if (!links.contains(*l)) {
                const std::string w = at(srdf, p.line).toString() + ": " + what + " names link '" +
                                      *l + "', which robot '" + urdf.name +
                                      "' does not have: ignored";
                log.warning(w);
                return false;
            }
        return true;
    };
    for (const auto& p : srdf.disabledCollisions)
        if (known(p, "disable_collisions")) disabled.insert(key(p.link1, p.link2));
    for (const auto& p : srdf.enabledCollisions)
        if (known(p, "enable_collisions")) enabled.insert(key(p.link1, p.link2));
    for (const auto& l : srdf.defaultDisabledLinks)
        defaultOff.insert(l);
    std::vector<std::string> solid;
    for (const auto& l : urdf.links)
        if (!l.collisions.empty()) solid.push_back(l.name);
    std::vector<std::pair<std::string, std::string>> pairs;
    for (std::size_t a = 0; a < solid.size(); ++a)
        for (std::size_t b = a + 1; b < solid.size(); ++b) {
            const auto k = key(solid[a], solid[b]);
            if (disabled.contains(k)) continue;
            if ((defaultOff.contains(k.first) || defaultOff.contains(k.second)) &&
                !enabled.contains(k))
                continue;
            pairs.push_back(k);
        }
    options.selfCollisionPairs = std::move(pairs);

    // The base: a planar (or floating: the planner moves it in the plane) virtual joint on the
    // URDF's root.
    std::set<std::string> children;
    for (const auto& j : urdf.joints)
        children.insert(j.child);
    for (const auto& v : srdf.virtualJoints) {
        if (!links.contains(v.childLink))
            return core::fail(core::badInput("virtual joint '" + v.name + "': child link '" +
                                                 v.childLink + "' is not in robot '" + urdf.name +
                                                 "'",
                                             at(srdf, v.line)));
        if (children.contains(v.childLink)) {
            log.warning(at(srdf, v.line).toString() + ": virtual joint '" + v.name +
                        "' is not on the root link: ignored");
            continue;
        }
        if (v.type == "floating")
            log.warning(at(srdf, v.line).toString() + ": virtual joint '" + v.name +
                        "' is floating: the planner moves the base in the plane only");
        options.planarBase = v.type == "planar" || v.type == "floating";
    }
    options.groups = std::move(*names);
    return {};
}

} // namespace ts::robot
