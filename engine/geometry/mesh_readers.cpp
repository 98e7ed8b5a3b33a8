// SPDX-License-Identifier: Apache-2.0
#include "geometry/mesh_readers.h"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

namespace ts::geometry {

namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (isBlank(s.front()) || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (isBlank(s.back()) || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// Splits off the next blank-separated token of `rest`.
std::string_view nextToken(std::string_view& rest) {
    std::size_t i = 0;
    while (i < rest.size() && isBlank(rest[i]))
        ++i;
    std::size_t j = i;
    while (j < rest.size() && !isBlank(rest[j]))
        ++j;
    const std::string_view token = rest.substr(i, j - i);
    rest.remove_prefix(j);
    return token;
}

bool parseNumber(std::string_view token, double& out) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
    return ec == std::errc() && p == token.data() + token.size() && std::isfinite(out);
}

bool parseIndex(std::string_view token, long long& out) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
    return ec == std::errc() && p == token.data() + token.size();
}

// Printable for a message: at most 40 bytes, control bytes shown as '?'.
std::string shown(std::string_view s) {
    std::string out(s.substr(0, 40));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    if (s.size() > 40) out += "...";
    return out;
}

class ObjParser {
public:
    ObjParser(double scale, const MeshLimits& limits, const ObjReferenceCheck& check)
        : scale_(scale), limits_(limits), check_(check), mesh_(std::make_shared<TriangleMesh>()) {}

    core::Result<std::shared_ptr<const TriangleMesh>> run(std::string_view text) {
        std::string joined; // a logical line made of '\'-continued physical lines
        int line = 0;
        int startLine = 0;
        std::size_t pos = 0;
        while (pos < text.size()) {
            std::size_t end = text.find('\n', pos);
            if (end == std::string_view::npos) end = text.size();
            std::string_view physical = text.substr(pos, end - pos);
            pos = end + 1;
            ++line;
            if (!physical.empty() && physical.back() == '\r') physical.remove_suffix(1);
            if (joined.empty()) startLine = line;
            if (!physical.empty() && physical.back() == '\\') {
                physical.remove_suffix(1);
                joined.append(physical);
                joined.push_back(' ');
                if (joined.size() > limits_.maxFileBytes) break;
                continue;
            }
            core::Status s;
            if (joined.empty()) {
                s = logicalLine(physical, startLine);
            } else {
                joined.append(physical);
                s = logicalLine(joined, startLine);
                joined.clear();
            }
            if (!s) return core::fail(s.error());
        }
        if (!joined.empty())
            if (auto s = logicalLine(joined, startLine); !s) return core::fail(s.error());
        // Positive indices may refer to vertices defined further down: check them at the end.
        for (std::size_t t = 0; t < mesh_->triangles.size(); ++t)
            for (auto i : mesh_->triangles[t])
                if (i >= mesh_->vertices.size())
                    return error(faceLines_[t], "face refers to vertex " + std::to_string(i + 1) +
                                                    ", but the file has only " +
                                                    std::to_string(mesh_->vertices.size()) +
                                                    " vertices");
        return std::shared_ptr<const TriangleMesh>(std::move(mesh_));
    }

private:
    double scale_;
    MeshLimits limits_;
    const ObjReferenceCheck& check_;
    std::shared_ptr<TriangleMesh> mesh_;
    std::vector<int> faceLines_; ///< the line of each triangle, for late index errors
    std::vector<std::uint32_t> polygon_;

    static std::unexpected<core::Error> error(int line, std::string message) {
        core::SourceLocation at;
        at.line = line;
        return core::fail(core::badInput(std::move(message), std::move(at)));
    }

    core::Status logicalLine(std::string_view text, int line) {
        if (auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
        std::string_view rest = text;
        const std::string_view keyword = nextToken(rest);
        if (keyword.empty()) return {};
        if (keyword == "v") return vertex(rest, line);
        if (keyword == "f" || keyword == "fo") return face(rest, line);
        if (keyword == "mtllib") {
            const std::string_view name = trim(rest);
            if (name.empty()) return error(line, "mtllib names no file");
            if (check_) {
                if (auto s = check_(std::string(name)); !s) {
                    core::Error e = s.error();
                    if (!e.location) e.location = core::SourceLocation{{}, line, 0};
                    return core::fail(std::move(e));
                }
            }
            return {};
        }
        // Texture coordinates, normals, groups, materials, smoothing, lines, points and the
        // free-form statements carry no geometry we use.
        return {};
    }

    core::Status vertex(std::string_view rest, int line) {
        double xyz[3];
        for (double& c : xyz) {
            const std::string_view token = nextToken(rest);
            if (token.empty()) return error(line, "vertex needs three coordinates");
            if (!parseNumber(token, c))
                return error(line,
                             "vertex coordinate '" + shown(token) + "' is not a finite number");
        }
        // An optional w or r g b follows; it must still be numbers.
        for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest)) {
            double ignored = 0.0;
            if (!parseNumber(token, ignored))
                return error(line, "vertex has a non-numeric value '" + shown(token) + "'");
        }
        if (mesh_->vertices.size() >= limits_.maxVertices)
            return error(line,
                         "mesh has more than " + std::to_string(limits_.maxVertices) + " vertices");
        mesh_->vertices.emplace_back(scale_ * xyz[0], scale_ * xyz[1], scale_ * xyz[2]);
        return {};
    }

    core::Status face(std::string_view rest, int line) {
        polygon_.clear();
        for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest)) {
            // v, v/vt, v//vn or v/vt/vn: only the vertex index matters here.
            const std::string_view first = token.substr(0, token.find('/'));
            long long index = 0;
            if (!parseIndex(first, index) || index == 0)
                return error(line, "face vertex '" + shown(token) + "' is not a vertex index");
            const auto count = static_cast<long long>(mesh_->vertices.size());
            if (index < 0) {
                if (-index > count)
                    return error(line, "face refers to vertex " + std::to_string(index) +
                                           " before the first one");
                index = count + index + 1;
            }
            if (index > static_cast<long long>(limits_.maxVertices))
                return error(line, "face refers to vertex " + std::to_string(index) +
                                       ", beyond the vertex limit");
            polygon_.push_back(static_cast<std::uint32_t>(index - 1));
        }
        if (polygon_.size() < 3)
            return error(line, "face needs at least three vertices, it has " +
                                   std::to_string(polygon_.size()));
        for (std::size_t k = 1; k + 1 < polygon_.size(); ++k) {
            if (mesh_->triangles.size() >= limits_.maxTriangles)
                return error(line, "mesh has more than " + std::to_string(limits_.maxTriangles) +
                                       " triangles");
            mesh_->triangles.push_back({polygon_[0], polygon_[k], polygon_[k + 1]});
            faceLines_.push_back(line);
        }
        return {};
    }
};

// Joins identical vertices (bit-equal coordinates) as triangles are added, within the limits.
class TriangleSink {
public:
    TriangleSink(double scale, const MeshLimits& limits)
        : scale_(scale), limits_(limits), mesh_(std::make_shared<TriangleMesh>()) {}

    /// Adds one triangle; false with the reason in `why` when a limit is reached.
    bool add(const std::array<std::array<double, 3>, 3>& corners, std::string& why) {
        if (mesh_->triangles.size() >= limits_.maxTriangles) {
            why = "mesh has more than " + std::to_string(limits_.maxTriangles) + " triangles";
            return false;
        }
        std::array<std::uint32_t, 3> t{};
        for (int k = 0; k < 3; ++k) {
            const Key key{std::bit_cast<std::uint64_t>(corners[k][0]),
                          std::bit_cast<std::uint64_t>(corners[k][1]),
                          std::bit_cast<std::uint64_t>(corners[k][2])};
            auto [it, added] = index_.try_emplace(key, 0u);
            if (added) {
                if (mesh_->vertices.size() >= limits_.maxVertices) {
                    why = "mesh has more than " + std::to_string(limits_.maxVertices) + " vertices";
                    return false;
                }
                it->second = static_cast<std::uint32_t>(mesh_->vertices.size());
                mesh_->vertices.emplace_back(scale_ * corners[k][0], scale_ * corners[k][1],
                                             scale_ * corners[k][2]);
            }
            t[k] = it->second;
        }
        mesh_->triangles.push_back(t);
        return true;
    }
    std::shared_ptr<const TriangleMesh> take() { return std::move(mesh_); }

private:
    using Key = std::array<std::uint64_t, 3>;
    struct KeyHash {
        std::size_t operator()(const Key& k) const noexcept {
            std::uint64_t h = 1469598103934665603ull;
            for (auto v : k)
                h = (h ^ v) * 1099511628211ull;
            return static_cast<std::size_t>(h ^ (h >> 29));
        }
    };
    double scale_;
    MeshLimits limits_;
    std::shared_ptr<TriangleMesh> mesh_;
    std::unordered_map<Key, std::uint32_t, KeyHash> index_;
};

core::Result<std::shared_ptr<const TriangleMesh>>
readBinaryStl(std::string_view bytes, std::uint32_t count, double scale, const MeshLimits& limits) {
    if (count > limits.maxTriangles)
        return core::fail(core::badInput("binary STL declares " + std::to_string(count) +
                                         " triangles, more than the limit of " +
                                         std::to_string(limits.maxTriangles)));
    TriangleSink sink(scale, limits);
    std::string why;
    for (std::uint32_t i = 0; i < count; ++i) {
        const char* facet = bytes.data() + 84 + std::size_t{50} * i;
        std::array<std::array<double, 3>, 3> corners{};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) {
                float f = 0.0F; // little-endian IEEE floats, after the 12-byte normal
                std::memcpy(&f, facet + 12 + 12 * k + 4 * c, sizeof f);
                if (!std::isfinite(f))
                    return core::fail(core::badInput("binary STL triangle " +
                                                     std::to_string(i + 1) +
                                                     " has a non-finite vertex"));
                corners[k][c] = static_cast<double>(f);
            }
        if (!sink.add(corners, why)) return core::fail(core::badInput(why));
    }
    return sink.take();
}

// ASCII STL: solid, then facets (facet normal n n n / outer loop / vertex x y z x3 / endloop /
// endfacet), then endsolid; several solids may follow one another.
class AsciiStlParser {
public:
    AsciiStlParser(std::string_view text, double scale, const MeshLimits& limits)
        : text_(text), sink_(scale, limits) {}

    core::Result<std::shared_ptr<const TriangleMesh>> run() {
        while (true) {
            std::string_view word = next();
            if (word.empty()) break;
            if (word != "solid") return expected("'solid'", word);
            skipLine(); // the solid's name
            for (word = next(); word == "facet"; word = next())
                if (auto s = facet(); !s) return core::fail(s.error());
            if (word.empty()) break; // a missing endsolid at the end is forgiven
            if (word != "endsolid") return expected("'facet' or 'endsolid'", word);
            skipLine();
        }
        return sink_.take();
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    TriangleSink sink_;

    std::string_view next() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') ++line_;
            if (!(isBlank(c) || c == '\n' || c == '\r')) break;
            ++pos_;
        }
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !isBlank(text_[pos_]) && text_[pos_] != '\n' &&
               text_[pos_] != '\r')
            ++pos_;
        return text_.substr(start, pos_ - start);
    }
    void skipLine() {
        while (pos_ < text_.size() && text_[pos_] != '\n')
            ++pos_;
    }
    std::unexpected<core::Error> expected(const std::string& what, std::string_view got) const {
        core::SourceLocation at;
        at.line = line_;
        return core::fail(
            core::badInput("expected " + what + ", found " +
                               (got.empty() ? "the end of the file" : "'" + shown(got) + "'"),
                           std::move(at)));
    }
    core::Status word(std::string_view want) {
        const std::string_view got = next();
        if (got != want) return expected("'" + std::string(want) + "'", got);
        return {};
    }
    core::Status numbers(std::array<double, 3>& out) {
        for (double& v : out) {
            const std::string_view got = next();
            if (!parseNumber(got, v)) return expected("a finite number", got);
        }
        return {};
    }
    core::Status facet() {
        std::array<double, 3> normal{};
        if (auto s = word("normal"); !s) return s;
        if (auto s = numbers(normal); !s) return s;
        if (auto s = word("outer"); !s) return s;
        if (auto s = word("loop"); !s) return s;
        std::array<std::array<double, 3>, 3> corners{};
        for (auto& corner : corners) {
            if (auto s = word("vertex"); !s) return s;
            if (auto s = numbers(corner); !s) return s;
        }
        if (auto s = word("endloop"); !s) return s;
        if (auto s = word("endfacet"); !s) return s;
        std::string why;
        if (!sink_.add(corners, why)) {
            core::SourceLocation at;
            at.line = line_;
            return core::fail(core::badInput(why, std::move(at)));
        }
        return {};
    }
};

} // namespace

core::Result<std::shared_ptr<const TriangleMesh>> readObj(std::string_view text, double scale,
                                                          const MeshLimits& limits,
                                                          const ObjReferenceCheck& checkReference) {
    return ObjParser(scale, limits, checkReference).run(text);
}

core::Result<std::shared_ptr<const TriangleMesh>> readStl(std::string_view bytes, double scale,
                                                          const MeshLimits& limits) {
    if (bytes.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, sizeof count);
        if (bytes.size() == 84 + std::uint64_t{50} * count)
            return readBinaryStl(bytes, count, scale, limits);
    }
    std::size_t first = 0;
    while (first < bytes.size() &&
           (isBlank(bytes[first]) || bytes[first] == '\n' || bytes[first] == '\r'))
        ++first;
    if (bytes.substr(first).starts_with("solid")) return AsciiStlParser(bytes, scale, limits).run();
    if (bytes.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, sizeof count);
        return core::fail(core::badInput("not an STL file: as binary STL it declares " +
                                         std::to_string(count) + " triangles, which take " +
                                         std::to_string(84 + std::uint64_t{50} * count) +
                                         " bytes, but it has " + std::to_string(bytes.size()) +
                                         "; as ASCII STL it does not begin with 'solid'"));
    }
    return core::fail(core::badInput("not an STL file: " + std::to_string(bytes.size()) +
                                     " bytes, too short for binary STL, and no 'solid' "
                                     "to begin ASCII STL"));
}

} // namespace ts::geometry
