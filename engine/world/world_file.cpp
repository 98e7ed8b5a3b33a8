// SPDX-License-Identifier: Apache-2.0
#include "world/world_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <queue>
#include <set>

#include <tinyxml2.h>

#include "core/text_file.h"
#include "core/xml_syntax.h"
#include "world/furniture.h"
#include "world/support.h"

namespace ts::world {

namespace {

using tinyxml2::XMLElement;

constexpr double kUnitQuaternionTolerance = 1e-6;

// ---------------------------------------------------------------------------------------------
// Reading

struct Ctx {
    std::string file;
    LoadReport* report = nullptr;

    core::SourceLocation at(const XMLElement* el) const {
        return {file, el ? el->GetLineNum() : 0, 0};
    }
    void error(const XMLElement* el, const std::string& entity, const std::string& msg) const {
        core::Error e = core::badInput(entity.empty() ? msg : entity + ": " + msg, at(el));
        report->errors.push_back(std::move(e));
    }
    void warning(const XMLElement* el, const std::string& entity, const std::string& msg) const {
        core::Error e = core::badInput(entity.empty() ? msg : entity + ": " + msg, at(el));
        report->warnings.push_back(std::move(e));
    }
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

std::optional<double> parseDouble(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<bool> parseBool(std::string_view text) {
    text = trim(text);
    if (text == "true" || text == "1" || text == "yes") return true;
    if (text == "false" || text == "0" || text == "no") return false;
    return std::nullopt;
}

// A number attribute: nullopt when absent (no error) or malformed (error reported, ok=false).
struct NumberReader {
    const Ctx& ctx;
    const std::string& entity;
    bool ok = true;

    std::optional<double> get(const XMLElement* el, const char* attr) {
        const char* v = el->Attribute(attr);
        if (!v) return std::nullopt;
        auto d = parseDouble(v);
        if (!d) {
            ctx.error(el, entity,
                      std::string("<") + el->Name() + "> attribute '" + attr +
                          "' is not a finite number: '" + v + "'");
            ok = false;
        }
        return d;
    }
    double getOr(const XMLElement* el, const char* attr, double fallback) {
        return get(el, attr).value_or(fallback);
    }
    std::optional<double> required(const XMLElement* el, const char* attr) {
        auto d = get(el, attr);
        if (!d && ok) {
            ctx.error(el, entity,
                      std::string("<") + el->Name() + "> needs attribute '" + attr + "'");
            ok = false;
        }
        return d;
    }
};

// The folder tree the files a mesh references (glTF buffers, OBJ mtllib) may come from: the
// world's folder when the mesh lies inside it, otherwise the mesh's own folder (a mesh the
// editor imported from elsewhere keeps working).
std::string referenceRootFor(const std::string& mesh, const std::string& baseDir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(baseDir.empty() ? "." : baseDir, ec);
    if (ec) return {};
    const fs::path real = fs::weakly_canonical(mesh, ec);
    if (ec) return {};
    const fs::path rel = real.lexically_relative(base);
    if (rel.empty() || *rel.begin() == "..") return {};
    return base.string();
}

struct Pending {
    const XMLElement* el = nullptr;
    Entity entity;
    std::string ref;     // empty or "world": the world
    std::string surface; // explicit surface attribute, empty = default
    bool hasSurfaceAttr = false;
    bool explicitKind = false;
    int fileIndex = 0;
};

// A <goal>, read once every entity is known (its names resolve to ids then).
struct PendingGoal {
    const XMLElement* el = nullptr;
    std::string text;
    std::optional<GoalPin> pin; ///< surface empty when the attribute is absent
};

bool readPose(const Ctx& ctx, const XMLElement* parent, const std::string& name,
              geometry::Pose& pose) {
    NumberReader nr{ctx, name};
    if (const XMLElement* p = parent->FirstChildElement("position")) {
        pose.position = {nr.getOr(p, "x", 0.0), nr.getOr(p, "y", 0.0), nr.getOr(p, "z", 0.0)};
    }
    if (const XMLElement* o = parent->FirstChildElement("orientation")) {
        const bool hasYaw = o->Attribute("yaw") != nullptr;
        if (hasYaw) {
            const double yaw = nr.getOr(o, "yaw", 0.0);
            pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
        } else {
            Eigen::Quaterniond q(nr.getOr(o, "w", 1.0), nr.getOr(o, "x", 0.0),
                                 nr.getOr(o, "y", 0.0), nr.getOr(o, "z", 0.0));
            // stableNorm: (1e200, 0, 0, 0) has norm 1e200, not inf (and normalises to the
            // identity instead of to zeros).
            const double n = q.coeffs().stableNorm();
            char shown[32];
            std::snprintf(shown, sizeof shown, "%.6g", n);
            if (nr.ok && n == 0.0) {
                ctx.error(o, name, "orientation is a zero quaternion");
                return false;
            }
            if (nr.ok && (n < 1e-9 || !std::isfinite(n))) {
                ctx.error(o, name,
                          std::string("orientation quaternion has norm ") + shown +
                              ", out of range for a rotation (expected near 1)");
                return false;
            }
            if (nr.ok && std::abs(n - 1.0) > kUnitQuaternionTolerance) {
                ctx.warning(o, name,
                            std::string("orientation quaternion has norm ") + shown +
                                "; normalised");
                q.coeffs() /= n;
            }
            pose.orientation = q;
        }
    }
    return nr.ok;
}

bool readColour(const Ctx& ctx, const XMLElement* parent, const std::string& name, Colour& c) {
    const XMLElement* el = parent->FirstChildElement("color");
    if (!el) el = parent->FirstChildElement("colour");
    if (!el) return true;
    NumberReader nr{ctx, name};
    c.r = nr.getOr(el, "r", c.r);
    c.g = nr.getOr(el, "g", c.g);
    c.b = nr.getOr(el, "b", c.b);
    c.a = nr.getOr(el, "a", c.a);
    for (double v : {c.r, c.g, c.b, c.a})
        if (nr.ok && (v < 0.0 || v > 1.0)) {
            ctx.error(el, name, "colour components must lie in [0, 1]");
            return false;
        }
    return nr.ok;
}

void readReference(const XMLElement* parent, Pending& p) {
    if (const XMLElement* r = parent->FirstChildElement("reference")) {
        if (const char* ref = r->Attribute("ref")) p.ref = trim(ref);
        if (const char* s = r->Attribute("surface")) {
            p.surface = trim(s);
            p.hasSurfaceAttr = true;
        }
    }
    if (p.ref == "world") p.ref.clear();
}

std::string readName(const XMLElement* el) {
    if (const char* n = el->Attribute("name")) return std::string(trim(n));
    if (const XMLElement* c = el->FirstChildElement("name"))
        if (const char* n = c->Attribute("name")) return std::string(trim(n));
    return {};
}

void warnUnknownChildren(const Ctx& ctx, const XMLElement* el, const std::string& name,
                         std::initializer_list<std::string_view> known) {
    for (const XMLElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string_view n = c->Name();
        if (std::ranges::find(known, n) == known.end())
            ctx.warning(c, name, "unknown element <" + std::string(n) + "> ignored");
    }
}

struct MeshCache {
    std::map<std::pair<std::string, double>, std::shared_ptr<const geometry::TriangleMesh>> meshes;
};

std::optional<Pending> readObject(const Ctx& ctx, const XMLElement* el, const LoadOptions& opt,
                                  const std::string& baseDir, MeshCache& cache) {
    Pending p;
    p.el = el;
    std::string name = readName(el);
    const std::string label = "object '" + name + "'";
    if (name.empty()) {
        ctx.error(el, "", "<object> has no <name name=\"...\"/>");
        return std::nullopt;
    }
    warnUnknownChildren(ctx, el, label,
                        {"name", "color", "colour", "size", "position", "orientation", "reference",
                         "shape", "graspable", "kind", "mesh"});
    p.entity.name = name;
    bool ok = readPose(ctx, el, label, p.entity.local);
    ok = readColour(ctx, el, label, p.entity.colour) && ok;
    readReference(el, p);

    if (const XMLElement* g = el->FirstChildElement("graspable")) {
        const char* v = g->Attribute("graspable");
        auto b = v ? parseBool(v) : std::optional<bool>(true);
        if (!b) {
            ctx.error(g, label, std::string("graspable must be true or false, got '") + v + "'");
            ok = false;
        } else {
            p.entity.graspable = *b;
        }
    }
    if (const XMLElement* k = el->FirstChildElement("kind")) {
        const char* v = k->Attribute("kind");
        const std::string kind = v ? std::string(trim(v)) : "";
        if (kind == "item")
            p.entity.kind = EntityKind::Item;
        else if (kind == "furniture")
            p.entity.kind = EntityKind::Furniture;
        else {
            ctx.error(k, label, "kind must be 'item' or 'furniture', got '" + kind + "'");
            ok = false;
        }
        p.explicitKind = true;
    }

    const XMLElement* shapeEl = el->FirstChildElement("shape");
    const char* shapeAttr = shapeEl ? shapeEl->Attribute("shape") : nullptr;
    if (!shapeAttr) {
        ctx.error(shapeEl ? shapeEl : el, label,
                  "needs <shape shape=\"box|cylinder|sphere|capsule|mesh\"/>");
        return std::nullopt;
    }
    const std::string shapeName(trim(shapeAttr));
    const XMLElement* sizeEl = el->FirstChildElement("size");
    NumberReader nr{ctx, label};
    auto needSize = [&]() {
        if (!sizeEl) ctx.error(el, label, "a " + shapeName + " needs a <size .../> element");
        return sizeEl != nullptr;
    };
    auto positive = [&](std::optional<double> v, const char* what) {
        if (!v) return false;
        if (*v <= 0.0) {
            ctx.error(sizeEl, label,
                      std::string(what) + " must be positive, got " + std::to_string(*v));
            return false;
        }
        return true;
    };
    geometry::Shape shape;
    if (shapeName == "box" || shapeName == "cube") {
        if (!needSize()) return std::nullopt;
        auto x = nr.required(sizeEl, "x"), y = nr.required(sizeEl, "y"),
             z = nr.required(sizeEl, "z");
        if (!positive(x, "size x") || !positive(y, "size y") || !positive(z, "size z"))
            return std::nullopt;
        shape = geometry::Box{Eigen::Vector3d(*x, *y, *z)};
    } else if (shapeName == "cylinder") {
        if (!needSize()) return std::nullopt;
        auto r = nr.required(sizeEl, "radius"), h = nr.required(sizeEl, "height");
        if (!positive(r, "radius") || !positive(h, "height")) return std::nullopt;
        shape = geometry::Cylinder{*r, *h};
    } else if (shapeName == "sphere") {
        if (!needSize()) return std::nullopt;
        auto r = nr.required(sizeEl, "radius");
        if (!positive(r, "radius")) return std::nullopt;
        shape = geometry::Sphere{*r};
    } else if (shapeName == "capsule") {
        if (!needSize()) return std::nullopt;
        auto r = nr.required(sizeEl, "radius"), l = nr.required(sizeEl, "length");
        if (!positive(r, "radius") || !positive(l, "length")) return std::nullopt;
        shape = geometry::Capsule{*r, *l};
    } else if (shapeName == "mesh") {
        const XMLElement* m = el->FirstChildElement("mesh");
        const char* file = m ? m->Attribute("file") : nullptr;
        if (!file || !*file) {
            ctx.error(m ? m : el, label, "a mesh needs <mesh file=\"...\" scale=\"...\"/>");
            return std::nullopt;
        }
        const double scale = nr.getOr(m, "scale", 1.0);
        if (!nr.ok) return std::nullopt;
        if (scale <= 0.0) {
            ctx.error(m, label, "mesh scale must be positive");
            return std::nullopt;
        }
        if (!opt.loadMeshes) {
            ctx.error(m, label, "meshes are not loaded in this context");
            return std::nullopt;
        }
        namespace fs = std::filesystem;
        fs::path path(file);
        if (path.is_relative() && !baseDir.empty()) path = fs::path(baseDir) / path;
        auto key = std::make_pair(path.lexically_normal().string(), scale);
        std::shared_ptr<const geometry::TriangleMesh> data;
        if (auto it = cache.meshes.find(key); it != cache.meshes.end()) {
            data = it->second;
        } else {
            auto r = geometry::importMesh(key.first, scale, opt.meshLimits,
                                          referenceRootFor(key.first, baseDir));
            if (!r) {
                ctx.error(m, label, "unreadable mesh: " + r.error().message);
                return std::nullopt;
            }
            data = *r;
            cache.meshes.emplace(key, data);
        }
        shape = geometry::Mesh{data, file, scale};
    } else {
        ctx.error(shapeEl, label,
                  "unknown shape '" + shapeName +
                      "' (expected box, cylinder, sphere, capsule or mesh)");
        return std::nullopt;
    }
    if (!nr.ok || !ok) return std::nullopt;
    p.entity.shapes.push_back(ShapeInstance{std::move(shape), {}, {}});
    if (!p.explicitKind)
        p.entity.kind =
            (p.entity.graspable || !p.ref.empty()) ? EntityKind::Item : EntityKind::Furniture;
    return p;
}

std::optional<Pending> readFurniture(const Ctx& ctx, const XMLElement* el, bool isTable) {
    Pending p;
    p.el = el;
    const std::string name = readName(el);
    const std::string label = std::string(isTable ? "table" : "shelf") + " '" + name + "'";
    if (name.empty()) {
        ctx.error(el, "", std::string("<") + el->Name() + "> needs a name attribute");
        return std::nullopt;
    }
    if (isTable)
        warnUnknownChildren(
            ctx, el, label,
            {"name", "size", "position", "orientation", "reference", "color", "colour", "legs"});
    else
        warnUnknownChildren(
            ctx, el, label,
            {"name", "size", "position", "orientation", "reference", "color", "colour", "boards"});
    geometry::Pose pose;
    bool ok = readPose(ctx, el, label, pose);
    Colour colour;
    const bool hasColour = el->FirstChildElement("color") || el->FirstChildElement("colour");
    ok = readColour(ctx, el, label, colour) && ok;
    readReference(el, p);
    NumberReader nr{ctx, label};
    const XMLElement* size = el->FirstChildElement("size");
    if (!size) {
        ctx.error(el, label, "needs <size width=\"...\" depth=\"...\" height=\"...\"/>");
        return std::nullopt;
    }
    core::Result<Entity> built = core::fail(core::badInput(""));
    if (isTable) {
        TableParams t;
        auto w = nr.required(size, "width"), d = nr.required(size, "depth"),
             h = nr.required(size, "height");
        if (!w || !d || !h) return std::nullopt;
        t.width = *w;
        t.depth = *d;
        t.height = *h;
        t.topThickness = nr.getOr(size, "top_thickness", t.topThickness);
        if (const XMLElement* legs = el->FirstChildElement("legs"))
            t.legSize = nr.getOr(legs, "size", t.legSize);
        if (!nr.ok) return std::nullopt;
        built = makeTable(name, t, pose);
    } else {
        ShelfParams s;
        auto w = nr.required(size, "width"), d = nr.required(size, "depth"),
             h = nr.required(size, "height");
        if (!w || !d || !h) return std::nullopt;
        s.width = *w;
        s.depth = *d;
        s.height = *h;
        if (const XMLElement* b = el->FirstChildElement("boards")) {
            const double count = nr.getOr(b, "count", s.boards);
            if (nr.ok && (count != std::floor(count) || count < 1 || count > 64)) {
                ctx.error(b, label, "board count must be a whole number between 1 and 64");
                return std::nullopt;
            }
            s.boards = static_cast<int>(count);
            s.bottom = nr.getOr(b, "bottom", s.bottom);
            s.spacing = nr.getOr(b, "spacing", s.spacing);
            s.thickness = nr.getOr(b, "thickness", s.thickness);
            if (const char* back = b->Attribute("back")) {
                auto v = parseBool(back);
                if (!v) {
                    ctx.error(b, label, "back must be true or false");
                    return std::nullopt;
                }
                s.back = *v;
            }
        }
        if (!nr.ok) return std::nullopt;
        built = makeShelf(name, s, pose);
    }
    if (!built) {
        ctx.error(size, label, built.error().message);
        return std::nullopt;
    }
    if (!ok) return std::nullopt;
    p.entity = std::move(*built);
    if (hasColour) p.entity.colour = colour;
    return p;
}

void readRobot(const Ctx& ctx, const XMLElement* el, RobotStart& robot) {
    NumberReader nr{ctx, "robot"};
    const XMLElement* src = el->FirstChildElement("start") ? el->FirstChildElement("start") : el;
    robot.x = nr.getOr(src, "x", robot.x);
    robot.y = nr.getOr(src, "y", robot.y);
    robot.yaw = nr.getOr(src, "yaw", robot.yaw);
    if (const char* a = src->Attribute("arm")) robot.armPose = trim(a);
}

/// <robot urdf srdf side>: the user's robot description (issue 18). The files must exist; the
/// robot module reads them when the world is planned.
void readRobotDescription(const Ctx& ctx, const XMLElement* el, const std::string& baseDir,
                          RobotDescription& d) {
    d = RobotDescription{};
    d.baseDir = baseDir;
    for (auto [name, field] : {std::pair{"urdf", &d.urdf}, std::pair{"srdf", &d.srdf}}) {
        const char* v = el->Attribute(name);
        if (!v) continue;
        *field = trim(v);
        if (field->empty()) {
            ctx.error(el, "robot",
                      std::string(name) + " is empty (leave it out for the bundled TIAGo)");
            continue;
        }
        const std::string path = d.path(*field);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec))
            ctx.error(el, "robot",
                      std::string(name) + " file '" + *field + "' not found" +
                          (path == *field ? "" : " (looked for " + path + ")"));
    }
    if (!d.srdf.empty() && d.urdf.empty())
        ctx.error(el, "robot", "srdf needs a urdf (the bundled TIAGo has its own groups)");
    if (const char* side = el->Attribute("side")) {
        d.side = trim(side);
        if (d.side != "right" && d.side != "left")
            ctx.error(el, "robot", "side must be 'right' or 'left', not '" + d.side + "'");
        else if (d.urdf.empty())
            ctx.error(el, "robot", "side needs a urdf (the bundled TIAGo has one arm)");
    }
}

void readPlanner(const Ctx& ctx, const XMLElement* el, PlannerSettings& ps) {
    NumberReader nr{ctx, "planner"};
    if (const char* s = el->Attribute("seed")) {
        const std::string_view t = trim(s);
        std::uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
            ctx.error(el, "planner",
                      std::string("seed must be a non-negative integer, got '") + s + "'");
        else
            ps.seed = v;
    }
    auto flag = [&](const char* attr, bool& out) {
        if (const char* v = el->Attribute(attr)) {
            auto b = parseBool(v);
            if (!b)
                ctx.error(el, "planner", std::string(attr) + " must be true or false");
            else
                out = *b;
        }
    };
    flag("optimal", ps.optimal);
    flag("top_grasp", ps.topGraspAllowed);
    flag("side_grasp", ps.sideGraspAllowed);
    if (auto t = nr.get(el, "time_budget")) {
        if (*t <= 0.0)
            ctx.error(el, "planner", "time_budget must be positive");
        else
            ps.timeBudget = *t;
    }
    if (auto m = nr.get(el, "max_iterations")) {
        if (*m < 1 || *m != std::floor(*m) || *m > 1e6)
            ctx.error(el, "planner", "max_iterations must be a positive whole number");
        else
            ps.maxIterations = static_cast<int>(*m);
    }
    for (const tinyxml2::XMLAttribute* a = el->FirstAttribute(); a; a = a->Next()) {
        static const std::set<std::string_view> known = {
            "seed", "optimal", "top_grasp", "side_grasp", "time_budget", "max_iterations"};
        if (!known.contains(a->Name()))
            ctx.warning(el, "planner",
                        std::string("unknown attribute '") + a->Name() + "' ignored");
    }
}

// A <goal>: its text and the attributes surface/x/y/yaw of a pinned placement.
void readGoal(const Ctx& ctx, const XMLElement* el, std::vector<PendingGoal>& goals) {
    const char* text = el->GetText();
    PendingGoal g;
    g.el = el;
    g.text = text ? std::string(trim(text)) : std::string();
    if (g.text.empty()) {
        ctx.error(el, "", "empty <goal>");
        return;
    }
    bool any = false;
    for (const tinyxml2::XMLAttribute* a = el->FirstAttribute(); a; a = a->Next()) {
        static const std::set<std::string_view> known = {"surface", "x", "y", "yaw"};
        if (known.contains(a->Name()))
            any = true;
        else
            ctx.warning(el, "", std::string("<goal> attribute '") + a->Name() + "' ignored");
    }
    if (any) {
        const std::string entity = "goal '" + g.text + "'";
        NumberReader nr{ctx, entity};
        GoalPin pin;
        const auto x = nr.required(el, "x");
        const auto y = nr.required(el, "y");
        pin.yaw = nr.getOr(el, "yaw", 0.0);
        if (const char* surface = el->Attribute("surface")) {
            pin.surface = trim(surface);
            if (pin.surface.empty()) {
                ctx.error(el, entity, "<goal> attribute 'surface' is empty");
                return;
            }
        }
        if (!nr.ok || !x || !y) return;
        pin.x = *x;
        pin.y = *y;
        g.pin = std::move(pin);
    }
    goals.push_back(std::move(g));
}

// Kahn's algorithm choosing the lowest index among ready nodes: parents before children,
// otherwise the given order. Returns nodes that are part of (or hang below) a cycle in `stuck`.
std::vector<std::size_t> orderParentsFirst(const std::vector<std::optional<std::size_t>>& parent,
                                           std::vector<std::size_t>& stuck) {
    const std::size_t n = parent.size();
    std::vector<std::vector<std::size_t>> kids(n);
    std::vector<int> waiting(n, 0);
    std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
    for (std::size_t i = 0; i < n; ++i) {
        if (parent[i]) {
            kids[*parent[i]].push_back(i);
            waiting[i] = 1;
        } else {
            ready.push(i);
        }
    }
    std::vector<std::size_t> order;
    order.reserve(n);
    while (!ready.empty()) {
        const std::size_t i = ready.top();
        ready.pop();
        order.push_back(i);
        for (std::size_t k : kids[i])
            if (--waiting[k] == 0) ready.push(k);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (waiting[i] > 0) stuck.push_back(i);
    return order;
}

} // namespace

LoadReport loadWorldReportFromString(std::string_view xml, const std::string& fileName,
                                     const LoadOptions& options) {
    LoadReport report;
    Ctx ctx{fileName, &report};
    if (xml.size() > options.maxFileBytes) {
        report.errors.push_back(core::badInput("world file is larger than the limit of " +
                                                   std::to_string(options.maxFileBytes) + " bytes",
                                               core::SourceLocation{fileName, 0, 0}));
        return report;
    }
    // XML is UTF-8 here; a stray byte would end up in a name and from there in JSON records
    // and PDDL, so the file is refused where the byte is.
    if (auto bad = core::firstInvalidUtf8(xml)) {
        const std::string_view before = xml.substr(0, *bad);
        const auto line = 1 + std::ranges::count(before, '\n');
        const auto lastNewline = before.rfind('\n');
        const auto column = lastNewline == std::string_view::npos ? *bad + 1 : *bad - lastNewline;
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(xml[*bad]));
        report.errors.push_back(core::badInput(
            std::string("the file is not valid UTF-8: byte ") + hex +
                " does not start a well-formed character",
            core::SourceLocation{fileName, static_cast<int>(line), static_cast<int>(column)}));
        return report;
    }
    tinyxml2::XMLDocument xdoc(/*processEntities=*/false, tinyxml2::COLLAPSE_WHITESPACE);
    if (xdoc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
        // tinyxml2's own text ("Error=XML_ERROR_PARSING_ATTRIBUTE ErrorID=7 …") means nothing
        // to a user: say what is wrong, where (line and column).
        if (const auto issue = core::findXmlSyntaxIssue(xml)) {
            report.errors.push_back(
                core::badInput("malformed XML: " + issue->message,
                               core::SourceLocation{fileName, issue->line, issue->column}));
        } else {
            report.errors.push_back(core::badInput(
                "malformed XML: the parser stopped here (" +
                    std::string(tinyxml2::XMLDocument::ErrorIDToName(xdoc.ErrorID())) + ")",
                core::SourceLocation{fileName, xdoc.ErrorLineNum(), 0}));
        }
        return report;
    }
    const XMLElement* root = xdoc.RootElement();
    if (!root || std::strcmp(root->Name(), "world") != 0) {
        ctx.error(root, "", "the root element must be <world version=\"1\">");
        return report;
    }
    const char* version = root->Attribute("version");
    if (!version || trim(version) != "1") {
        ctx.error(root, "",
                  std::string("unsupported world version '") + (version ? version : "") +
                      "' (this build reads version 1)");
        return report;
    }

    WorldDocument doc;
    if (const char* n = root->Attribute("name")) doc.name = trim(n);
    std::string baseDir = options.baseDir;
    if (baseDir.empty() && fileName != "<string>") {
        const auto parent = std::filesystem::path(fileName).parent_path();
        baseDir = parent.empty() ? "." : parent.string();
    }

    MeshCache meshes;
    std::vector<Pending> pending;
    std::vector<PendingGoal> goals;
    bool sawRobot = false, sawPlanner = false;
    for (const XMLElement* el = root->FirstChildElement(); el; el = el->NextSiblingElement()) {
        const std::string_view tag = el->Name();
        if (pending.size() >= options.maxEntities) {
            ctx.error(el, "", "more than " + std::to_string(options.maxEntities) + " entities");
            break;
        }
        std::optional<Pending> p;
        if (tag == "object")
            p = readObject(ctx, el, options, baseDir, meshes);
        else if (tag == "table")
            p = readFurniture(ctx, el, true);
        else if (tag == "shelf" || tag == "bookcase")
            p = readFurniture(ctx, el, false);
        else if (tag == "robot") {
            if (sawRobot) ctx.warning(el, "", "second <robot> element overrides the first");
            sawRobot = true;
            readRobot(ctx, el, doc.robot);
            readRobotDescription(ctx, el, baseDir, doc.robotDescription);
        } else if (tag == "planner") {
            if (sawPlanner) ctx.warning(el, "", "second <planner> element overrides the first");
            sawPlanner = true;
            readPlanner(ctx, el, doc.planner);
        } else if (tag == "goal") {
            readGoal(ctx, el, goals);
        } else {
            ctx.warning(el, "", "unknown element <" + std::string(tag) + "> ignored");
        }
        if (p) {
            p->fileIndex = static_cast<int>(pending.size());
            pending.push_back(std::move(*p));
        }
    }

    // Names and references.
    std::map<std::string, std::size_t> byName;
    std::vector<bool> dropped(pending.size(), false);
    for (std::size_t i = 0; i < pending.size(); ++i) {
        const std::string& n = pending[i].entity.name;
        if (n == "world") {
            ctx.error(pending[i].el, "'world'", "the name 'world' is reserved for the root frame");
            dropped[i] = true;
            continue;
        }
        auto [it, inserted] = byName.emplace(n, i);
        if (!inserted) {
            ctx.error(pending[i].el, "'" + n + "'",
                      "duplicate name (first defined on line " +
                          std::to_string(pending[it->second].el->GetLineNum()) + ")");
            dropped[i] = true;
        }
    }
    std::vector<std::optional<std::size_t>> parent(pending.size());
    for (std::size_t i = 0; i < pending.size(); ++i) {
        if (dropped[i] || pending[i].ref.empty()) continue;
        auto it = byName.find(pending[i].ref);
        if (it == byName.end()) {
            ctx.error(pending[i].el, "'" + pending[i].entity.name + "'",
                      "unknown reference '" + pending[i].ref + "'");
            dropped[i] = true;
        } else if (it->second == i) {
            ctx.error(pending[i].el, "'" + pending[i].entity.name + "'",
                      "reference cycle: the entity references itself");
            dropped[i] = true;
        } else {
            parent[i] = it->second;
        }
    }
    std::vector<std::size_t> stuck;
    const std::vector<std::size_t> order = orderParentsFirst(parent, stuck);
    for (std::size_t i : stuck) {
        if (dropped[i]) continue;
        // Report each entity that is on a cycle, naming the cycle.
        std::size_t j = i;
        std::string path = pending[i].entity.name;
        bool onCycle = false;
        for (std::size_t steps = 0; steps <= pending.size() && parent[j]; ++steps) {
            j = *parent[j];
            path += " -> " + pending[j].entity.name;
            if (j == i) {
                onCycle = true;
                break;
            }
        }
        if (onCycle)
            ctx.error(pending[i].el, "'" + pending[i].entity.name + "'",
                      "reference cycle: " + path);
        dropped[i] = true;
    }

    // Which entities are referenced: a plain object that is referenced offers its top face.
    std::vector<bool> referenced(pending.size(), false);
    for (std::size_t i = 0; i < pending.size(); ++i)
        if (parent[i]) referenced[*parent[i]] = true;

    std::vector<bool> added(pending.size(), false);
    std::vector<EntityId> ids(pending.size(), kWorld);
    for (std::size_t i : order) {
        if (dropped[i]) continue;
        Pending& p = pending[i];
        if (parent[i] && !added[*parent[i]]) continue; // the parent had an error
        Entity& e = p.entity;
        // Furniture and what something rests on offer their top; any other entity does when
        // its top is flat (a tray, a box, an upright cylinder can carry an item).
        if (e.furniture == FurnitureType::None && e.surfaces.empty())
            refreshTopSurface(e, referenced[i]);
        if (parent[i]) {
            const Entity* pe = doc.scene.find(ids[*parent[i]]);
            e.parent = pe->id;
            if (p.hasSurfaceAttr && !p.surface.empty()) {
                if (!pe->surface(p.surface)) {
                    std::string list;
                    for (const auto& s : pe->surfaces)
                        list += (list.empty() ? "" : ", ") + s.name;
                    ctx.error(p.el, "'" + e.name + "'",
                              "'" + pe->name + "' has no support surface '" + p.surface + "'" +
                                  (list.empty() ? "" : " (it has: " + list + ")"));
                    continue;
                }
                e.parentSurface = p.surface;
            } else if (!pe->surfaces.empty()) {
                e.parentSurface = pe->surfaces.front().name;
            }
        }
        const std::string name = e.name;
        auto id = doc.scene.add(std::move(e));
        if (!id) {
            ctx.error(p.el, "'" + name + "'", id.error().message);
            continue;
        }
        ids[i] = *id;
        added[i] = true;
    }

    // Goals: every name must be an entity (or the robot); a pin needs a placement goal on an
    // entity with that surface, at most one per item, clear of what the robot cannot move.
    for (const PendingGoal& pg : goals) {
        auto goal = parseGoal(pg.text, doc.scene);
        if (!goal) {
            ctx.error(pg.el, "", goal.error().message);
            continue;
        }
        if (pg.pin) {
            const std::string quoted = "goal '" + pg.text + "': ";
            if (!goal->isPlacement() || goal->owner() == kRobotArg) {
                ctx.error(pg.el, "",
                          quoted + "a pinned placement (surface, x, y, yaw) needs a goal "
                                   "(attached_to ITEM SURFACE-OWNER)");
                continue;
            }
            GoalPin pin = *pg.pin;
            const Entity* owner = doc.scene.find(goal->owner());
            if (pin.surface.empty() && owner && !owner->surfaces.empty())
                pin.surface = owner->surfaces.front().name;
            const std::string item = argName(goal->item(), doc.scene);
            if (std::ranges::any_of(
                    doc.goals, [&](const Goal& q) { return q.pin && q.item() == goal->item(); })) {
                ctx.error(pg.el, "", quoted + item + " already has a pinned placement");
                continue;
            }
            auto pose = pinnedPose(doc.scene, goal->item(), goal->owner(), pin);
            if (!pose) {
                ctx.error(pg.el, "",
                          "pinned placement of " + item + " on " +
                              argName(goal->owner(), doc.scene) + ": " + pose.error().message);
                continue;
            }
            goal->pin = std::move(pin);
            std::vector<Goal> with = doc.goals;
            with.push_back(*goal);
            if (auto clash = overlappingPins(doc.scene, with)) {
                ctx.error(pg.el, "", *clash);
                continue;
            }
        }
        doc.goals.push_back(std::move(*goal));
    }

    // Overlapping furniture (a warning: shelves against each other are legitimate when they
    // only touch, so only real overlaps of shape bounds count).
    std::vector<std::pair<EntityId, std::vector<geometry::Aabb>>> furniture;
    doc.scene.forEach([&](const Entity& e) {
        if (e.kind != EntityKind::Furniture || e.parent != kWorld) return;
        std::vector<geometry::Aabb> boxes;
        const geometry::Pose w = doc.scene.globalPose(e.id);
        for (const auto& s : e.shapes)
            boxes.push_back(geometry::shapeAabb(s.shape, w * s.entity_T_shape));
        furniture.emplace_back(e.id, std::move(boxes));
    });
    for (std::size_t i = 0; i < furniture.size(); ++i)
        for (std::size_t j = i + 1; j < furniture.size(); ++j) {
            bool overlap = false;
            for (const auto& a : furniture[i].second)
                for (const auto& b : furniture[j].second)
                    if (a.inflated(-1e-4).intersects(b.inflated(-1e-4))) overlap = true;
            if (overlap) {
                const Entity* a = doc.scene.find(furniture[i].first);
                const Entity* b = doc.scene.find(furniture[j].first);
                const auto ia = byName.find(a->name);
                ctx.warning(ia != byName.end() ? pending[ia->second].el : root, "'" + a->name + "'",
                            "overlaps furniture '" + b->name + "'");
            }
        }

    if (report.errors.empty()) {
        doc.warnings = report.warnings;
        report.document = std::move(doc);
    }
    return report;
}

LoadReport loadWorldReport(const std::string& path, const LoadOptions& options) {
    auto text = core::readTextFile(path, options.maxFileBytes);
    if (!text) {
        LoadReport report;
        core::Error e = text.error();
        e.location = core::SourceLocation{path, 0, 0};
        report.errors.push_back(std::move(e));
        return report;
    }
    return loadWorldReportFromString(*text, path, options);
}

namespace {
core::Result<WorldDocument> firstError(LoadReport&& report) {
    if (report.document) return std::move(*report.document);
    core::Error e =
        report.errors.empty() ? core::internalError("world failed to load") : report.errors.front();
    if (report.errors.size() > 1)
        e.message += " (and " + std::to_string(report.errors.size() - 1) + " more error" +
                     (report.errors.size() > 2 ? "s" : "") + ")";
    return core::fail(std::move(e));
}
} // namespace

core::Result<WorldDocument> loadWorld(const std::string& path, const LoadOptions& options) {
    return firstError(loadWorldReport(path, options));
}

core::Result<WorldDocument> loadWorldFromString(std::string_view xml, const std::string& fileName,
                                                const LoadOptions& options) {
    return firstError(loadWorldReportFromString(xml, fileName, options));
}

// ---------------------------------------------------------------------------------------------
// Writing

namespace {

std::string num(double v) {
    if (v == 0.0) return "0"; // no "-0"
    char buf[64];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    if (ec != std::errc()) return "0";
    return std::string(buf, ptr);
}

void setNum(XMLElement* el, const char* attr, double v) {
    el->SetAttribute(attr, num(v).c_str());
}

XMLElement* child(XMLElement* parent, const char* name) {
    XMLElement* el = parent->GetDocument()->NewElement(name);
    parent->InsertEndChild(el);
    return el;
}

void writePose(XMLElement* el, const geometry::Pose& pose) {
    XMLElement* p = child(el, "position");
    setNum(p, "x", pose.position.x());
    setNum(p, "y", pose.position.y());
    setNum(p, "z", pose.position.z());
    XMLElement* o = child(el, "orientation");
    setNum(o, "x", pose.orientation.x());
    setNum(o, "y", pose.orientation.y());
    setNum(o, "z", pose.orientation.z());
    setNum(o, "w", pose.orientation.w());
}

void writeColour(XMLElement* el, const Colour& c) {
    XMLElement* e = child(el, "color");
    setNum(e, "r", c.r);
    setNum(e, "g", c.g);
    setNum(e, "b", c.b);
    if (c.a != 1.0) setNum(e, "a", c.a);
}

// The pose as the reader expects it: in the frame of the parent's surface that the written
// reference selects (its first surface when the element names none).
geometry::Pose writtenPose(const Scene& scene, const Entity& e) {
    if (e.parent == kWorld) return e.local;
    const Entity* p = scene.find(e.parent);
    if (!p) return scene.globalPose(e.id);
    if (e.parentSurface.empty() && !p->surfaces.empty())
        return p->surfaces.front().entity_T_surface.inverse() * e.local;
    return e.local;
}

void writeReference(XMLElement* el, const Scene& scene, const Entity& e) {
    if (e.parent == kWorld) return;
    const Entity* p = scene.find(e.parent);
    if (!p) return;
    XMLElement* r = child(el, "reference");
    r->SetAttribute("ref", p->name.c_str());
    if (!e.parentSurface.empty() &&
        (p->surfaces.empty() || p->surfaces.front().name != e.parentSurface))
        r->SetAttribute("surface", e.parentSurface.c_str());
}

// Scene order with parents before children (same rule as the reader, so a reload keeps it).
std::vector<EntityId> canonicalOrder(const Scene& scene) {
    const std::vector<EntityId> ids = scene.ids();
    std::map<std::uint32_t, std::size_t> index;
    for (std::size_t i = 0; i < ids.size(); ++i)
        index[toIndex(ids[i])] = i;
    std::vector<std::optional<std::size_t>> parent(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const Entity* e = scene.find(ids[i]);
        if (e->parent != kWorld) parent[i] = index.at(toIndex(e->parent));
    }
    std::vector<std::size_t> stuck;
    std::vector<EntityId> out;
    for (std::size_t i : orderParentsFirst(parent, stuck))
        out.push_back(ids[i]);
    return out;
}

} // namespace

std::string RobotDescription::path(const std::string& written) const {
    const std::filesystem::path p(written);
    if (written.empty() || p.is_absolute() || baseDir.empty()) return written;
    return (std::filesystem::path(baseDir) / p).lexically_normal().string();
}

std::string saveWorldToString(const WorldDocument& doc) {
    tinyxml2::XMLDocument x(false);
    x.InsertEndChild(x.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\""));
    XMLElement* root = x.NewElement("world");
    x.InsertEndChild(root);
    root->SetAttribute("version", "1");
    if (!doc.name.empty()) root->SetAttribute("name", doc.name.c_str());

    XMLElement* robot = child(root, "robot");
    setNum(robot, "x", doc.robot.x);
    setNum(robot, "y", doc.robot.y);
    setNum(robot, "yaw", doc.robot.yaw);
    if (!doc.robot.armPose.empty()) robot->SetAttribute("arm", doc.robot.armPose.c_str());
    const RobotDescription& rd = doc.robotDescription;
    if (!rd.urdf.empty()) robot->SetAttribute("urdf", rd.urdf.c_str());
    if (!rd.srdf.empty()) robot->SetAttribute("srdf", rd.srdf.c_str());
    if (!rd.side.empty()) robot->SetAttribute("side", rd.side.c_str());

    XMLElement* planner = child(root, "planner");
    planner->SetAttribute("seed", std::to_string(doc.planner.seed).c_str());
    planner->SetAttribute("optimal", doc.planner.optimal ? "true" : "false");
    setNum(planner, "time_budget", doc.planner.timeBudget);
    planner->SetAttribute("top_grasp", doc.planner.topGraspAllowed ? "true" : "false");
    planner->SetAttribute("side_grasp", doc.planner.sideGraspAllowed ? "true" : "false");
    planner->SetAttribute("max_iterations", doc.planner.maxIterations);

    const Scene& scene = doc.scene;
    for (EntityId id : canonicalOrder(scene)) {
        const Entity& e = *scene.find(id);
        if (e.furniture == FurnitureType::Table || e.furniture == FurnitureType::Shelf) {
            const bool table = e.furniture == FurnitureType::Table;
            XMLElement* el = child(root, table ? "table" : "shelf");
            el->SetAttribute("name", e.name.c_str());
            XMLElement* size = child(el, "size");
            if (table) {
                setNum(size, "width", e.table.width);
                setNum(size, "depth", e.table.depth);
                setNum(size, "height", e.table.height);
                setNum(size, "top_thickness", e.table.topThickness);
                setNum(child(el, "legs"), "size", e.table.legSize);
            } else {
                setNum(size, "width", e.shelf.width);
                setNum(size, "depth", e.shelf.depth);
                setNum(size, "height", e.shelf.height);
                XMLElement* b = child(el, "boards");
                b->SetAttribute("count", e.shelf.boards);
                setNum(b, "bottom", e.shelf.bottom);
                setNum(b, "spacing", e.shelf.spacing);
                setNum(b, "thickness", e.shelf.thickness);
                b->SetAttribute("back", e.shelf.back ? "true" : "false");
            }
            writePose(el, writtenPose(scene, e));
            writeReference(el, scene, e);
            writeColour(el, e.colour);
            continue;
        }
        if (e.shapes.size() != 1) continue; // frames and multi-shape entities are runtime-only
        XMLElement* el = child(root, "object");
        child(el, "name")->SetAttribute("name", e.name.c_str());
        writeColour(el, e.colour);
        const geometry::Shape& shape = e.shapes.front().shape;
        XMLElement* size = nullptr;
        if (!std::holds_alternative<geometry::Mesh>(shape)) size = child(el, "size");
        std::visit(
            [&](const auto& s) {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, geometry::Box>) {
                    setNum(size, "x", s.size.x());
                    setNum(size, "y", s.size.y());
                    setNum(size, "z", s.size.z());
                } else if constexpr (std::is_same_v<T, geometry::Cylinder>) {
                    setNum(size, "radius", s.radius);
                    setNum(size, "height", s.height);
                } else if constexpr (std::is_same_v<T, geometry::Sphere>) {
                    setNum(size, "radius", s.radius);
                } else if constexpr (std::is_same_v<T, geometry::Capsule>) {
                    setNum(size, "radius", s.radius);
                    setNum(size, "length", s.length);
                }
            },
            shape);
        // The shape's offset inside a single-shape object is folded into the pose.
        writePose(el, writtenPose(scene, e) * e.shapes.front().entity_T_shape);
        writeReference(el, scene, e);
        child(el, "shape")->SetAttribute("shape", geometry::toString(geometry::shapeType(shape)));
        if (const auto* m = std::get_if<geometry::Mesh>(&shape)) {
            XMLElement* me = child(el, "mesh");
            me->SetAttribute("file", m->source.c_str());
            setNum(me, "scale", m->scale);
        }
        child(el, "graspable")->SetAttribute("graspable", e.graspable ? "true" : "false");
        const EntityKind defaultKind =
            (e.graspable || e.parent != kWorld) ? EntityKind::Item : EntityKind::Furniture;
        if (e.kind != defaultKind && e.kind != EntityKind::Frame)
            child(el, "kind")->SetAttribute("kind", toString(e.kind));
    }
    for (const Goal& g : doc.goals) {
        XMLElement* el = child(root, "goal");
        if (g.pin) {
            el->SetAttribute("surface", g.pin->surface.c_str());
            setNum(el, "x", g.pin->x);
            setNum(el, "y", g.pin->y);
            setNum(el, "yaw", g.pin->yaw);
        }
        el->SetText(goalText(g, scene).c_str());
    }
    tinyxml2::XMLPrinter printer;
    x.Print(&printer);
    return std::string(printer.CStr());
}

core::Status saveWorld(const WorldDocument& doc, const std::string& path) {
    const RobotDescription& rd = doc.robotDescription;
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path folder = fs::absolute(fs::path(path), ec).parent_path().lexically_normal();
    const bool moves =
        !rd.empty() && !ec &&
        fs::absolute(rd.baseDir.empty() ? "." : rd.baseDir, ec).lexically_normal() != folder;
    if (!moves) return core::writeFileAtomic(path, saveWorldToString(doc));
    // Saved into another folder: relative robot paths are rewritten against it, so they
    // still name the same files.
    WorldDocument copy = doc;
    RobotDescription& out = copy.robotDescription;
    for (std::string* p : {&out.urdf, &out.srdf}) {
        if (p->empty() || fs::path(*p).is_absolute()) continue;
        const fs::path target = fs::absolute(rd.path(*p), ec).lexically_normal();
        const fs::path rel = target.lexically_relative(folder);
        *p = rel.empty() ? target.string() : rel.string();
    }
    out.baseDir = folder.string();
    return core::writeFileAtomic(path, saveWorldToString(copy));
}

} // namespace ts::world
