#include "runtime/geometry/ObjFormat.h"

#include "runtime/core/Text.h"
#include "runtime/geometry/internal/MeshText.h"
#include "runtime/io/File.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace kage::geometry {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
constexpr int kMaxErrors = 20;

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/** Cursor over one line, tracking the column of each token for diagnostics. */
struct LineCursor {
    const char* begin;
    const char* pos;
    const char* end;

    void skipSpace() {
        while (pos < end && isSpace(*pos))
            ++pos;
    }
    bool atEnd() {
        skipSpace();
        return pos >= end || *pos == '#';
    }
    std::string_view token() {
        skipSpace();
        const char* start = pos;
        while (pos < end && !isSpace(*pos))
            ++pos;
        return {start, static_cast<std::size_t>(pos - start)};
    }
    int column() const { return static_cast<int>(pos - begin) + 1; }
};

bool parseFloat(std::string_view s, float& out) {
    const char* b = s.data();
    const char* e = b + s.size();
    if (b < e && *b == '+') ++b;
    auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

struct CornerKey {
    std::uint32_t v, vt, vn;
};

class ObjParser {
public:
    ObjParser(const std::string& fileName, core::Diagnostics& diagnostics, ObjSideInfo* side)
        : m_file(fileName), m_diagnostics(diagnostics), m_side(side) {}

    std::optional<Mesh> parse(std::string_view text) {
        if (!detail::checkMeshText(text, m_file, m_diagnostics)) return std::nullopt;
        // A byte-order mark would otherwise hide the first line's keyword (`\xEF\xBB\xBFv`).
        text = detail::withoutByteOrderMark(text);
        const char* p = text.data();
        const char* end = p + text.size();
        int line = 0;
        while (p < end && m_errors < kMaxErrors) {
            const char* lineEnd =
                static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
            if (!lineEnd) lineEnd = end;
            ++line;
            parseLine(LineCursor{p, p, lineEnd}, line);
            p = lineEnd + 1;
        }
        if (m_errors > 0) return std::nullopt;
        finish();
        return std::move(m_mesh);
    }

private:
    void error(int line, int column, std::string message) {
        m_diagnostics.error({m_file, line, column}, std::move(message));
        ++m_errors;
    }

    void parseLine(LineCursor c, int line) {
        if (c.atEnd()) return;
        int keywordColumn = c.column();
        std::string_view keyword = c.token();
        if (keyword == "v") {
            float x[7];
            int n = readFloats(c, line, x, 7);
            if (n < 0) return;
            if (n != 3 && n != 4 && n != 6 && n != 7) {
                error(line, keywordColumn,
                      "`v` needs x y z (optionally w, or r g b), found " + std::to_string(n) +
                          " numbers");
                return;
            }
            m_positions.push_back({x[0], x[1], x[2]});
            if (n >= 6) {
                m_colors.resize(m_positions.size() - 1, glm::vec4(1));
                m_colors.push_back({x[n - 3], x[n - 2], x[n - 1], 1.0f});
            }
        } else if (keyword == "vt") {
            float x[3];
            int n = readFloats(c, line, x, 3);
            if (n < 0) return;
            if (n < 1) {
                error(line, keywordColumn, "`vt` needs u [v [w]]");
                return;
            }
            m_uvs.push_back({x[0], n > 1 ? x[1] : 0.0f});
        } else if (keyword == "vn") {
            float x[3];
            int n = readFloats(c, line, x, 3);
            if (n < 0) return;
            if (n != 3) {
                error(line, keywordColumn,
                      "`vn` needs x y z, found " + std::to_string(n) + " numbers");
                return;
            }
            m_normals.push_back({x[0], x[1], x[2]});
        } else if (keyword == "f") {
            parseFace(c, line, keywordColumn);
        } else if (keyword == "g" || keyword == "o") {
            std::string_view rest =
                core::trim(std::string_view(c.pos, static_cast<std::size_t>(c.end - c.pos)));
            m_groupName = std::string(rest);
        } else if (keyword == "usemtl") {
            m_material = std::string(
                core::trim(std::string_view(c.pos, static_cast<std::size_t>(c.end - c.pos))));
        } else if (keyword == "l" || keyword == "p") {
            if (m_side && m_side->firstNonTriangle.line == 0)
                m_side->firstNonTriangle = {line, keywordColumn, -1, -1};
        } else if (keyword == "mtllib") {
            if (m_side)
                m_side->materialLibraries.emplace_back(
                    core::trim(std::string_view(c.pos, static_cast<std::size_t>(c.end - c.pos))));
        }
        // s, l, p, vp, cstype and other free-form keywords carry nothing a triangle mesh keeps.
    }

    /** Reads up to `max` numbers to the end of the line; -1 after reporting an error. */
    int readFloats(LineCursor& c, int line, float* out, int max) {
        int n = 0;
        while (!c.atEnd()) {
            int column = c.column();
            std::string_view t = c.token();
            if (n == max) {
                error(line, column, "too many numbers (at most " + std::to_string(max) + ")");
                return -1;
            }
            if (!parseFloat(t, out[n])) {
                error(line, column,
                      "expected a finite number, found `" + std::string(t.substr(0, 40)) + "`");
                return -1;
            }
            ++n;
        }
        return n;
    }

    /** Resolves a 1-based (or negative, relative) OBJ index; kNone after reporting an error. */
    std::uint32_t resolve(std::string_view s, std::size_t count, const char* what, int line,
                          int column) {
        long long value = 0;
        const char* b = s.data();
        const char* e = b + s.size();
        auto r = std::from_chars(b, e, value);
        if (r.ec != std::errc() || r.ptr != e) {
            error(line, column,
                  std::string("expected a ") + what + " index, found `" +
                      std::string(s.substr(0, 40)) + "`");
            return kNone;
        }
        long long resolved = value > 0 ? value - 1 : static_cast<long long>(count) + value;
        if (value == 0 || resolved < 0 || resolved >= static_cast<long long>(count)) {
            error(line, column,
                  std::string(what) + " index " + std::to_string(value) + " is out of range (" +
                      std::to_string(count) + " defined so far)");
            return kNone;
        }
        return static_cast<std::uint32_t>(resolved);
    }

    void parseFace(LineCursor& c, int line, int keywordColumn) {
        m_corners.clear();
        while (!c.atEnd()) {
            int column = c.column();
            std::string_view t = c.token();
            std::string_view parts[3];
            int partCount = 0;
            std::size_t start = 0;
            for (std::size_t i = 0; i <= t.size(); ++i) {
                if (i == t.size() || t[i] == '/') {
                    if (partCount == 3) {
                        error(line, column,
                              "a face corner has at most three parts (v/vt/vn), found `" +
                                  std::string(t.substr(0, 40)) + "`");
                        return;
                    }
                    parts[partCount++] = t.substr(start, i - start);
                    start = i + 1;
                }
            }
            CornerKey key{kNone, kNone, kNone};
            key.v = resolve(parts[0], m_positions.size(), "position", line, column);
            if (key.v == kNone) return;
            if (partCount > 1 && !parts[1].empty()) {
                key.vt = resolve(parts[1], m_uvs.size(), "texture coordinate", line, column);
                if (key.vt == kNone) return;
            }
            if (partCount > 2 && !parts[2].empty()) {
                key.vn = resolve(parts[2], m_normals.size(), "normal", line, column);
                if (key.vn == kNone) return;
            } else if (partCount > 2) {
                error(line, column, "empty normal index in `" + std::string(t.substr(0, 40)) + "`");
                return;
            }
            m_corners.push_back(vertexFor(key));
        }
        if (m_corners.size() < 3) {
            error(line, keywordColumn,
                  "a face needs at least 3 corners, found " + std::to_string(m_corners.size()));
            return;
        }
        if (m_currentSubmesh == kNone || m_submeshName != m_groupName ||
            m_submeshMaterial != m_material) {
            m_currentSubmesh = m_mesh.submeshFor(m_groupName, m_material);
            m_submeshName = m_groupName;
            m_submeshMaterial = m_material;
        }
        for (std::size_t i = 1; i + 1 < m_corners.size(); ++i) {
            m_mesh.addTriangle(m_corners[0], m_corners[i], m_corners[i + 1], m_currentSubmesh);
            if (m_side) m_side->triangleOrigins.push_back({line, keywordColumn, m_faces, -1});
        }
        ++m_faces;
    }

    std::uint32_t vertexFor(const CornerKey& key) {
        if (m_firstVertexOfPosition.size() < m_positions.size())
            m_firstVertexOfPosition.resize(m_positions.size(), kNone);
        std::uint32_t v = m_firstVertexOfPosition[key.v];
        while (v != kNone) {
            const CornerKey& k = m_vertexKeys[v];
            if (k.vt == key.vt && k.vn == key.vn) return v;
            v = m_nextVertex[v];
        }
        v = static_cast<std::uint32_t>(m_vertexKeys.size());
        m_vertexKeys.push_back(key);
        m_nextVertex.push_back(m_firstVertexOfPosition[key.v]);
        m_firstVertexOfPosition[key.v] = v;
        return v;
    }

    void finish() {
        const std::size_t n = m_vertexKeys.size();
        bool anyUv = false, anyNormal = false, allNormals = true;
        for (const CornerKey& k : m_vertexKeys) {
            anyUv |= k.vt != kNone;
            anyNormal |= k.vn != kNone;
            allNormals &= k.vn != kNone;
        }
        m_mesh.positions.resize(n);
        for (std::size_t v = 0; v < n; ++v)
            m_mesh.positions[v] = m_positions[m_vertexKeys[v].v];
        if (!m_colors.empty()) {
            m_colors.resize(m_positions.size(), glm::vec4(1));
            m_mesh.colors.resize(n);
            for (std::size_t v = 0; v < n; ++v)
                m_mesh.colors[v] = m_colors[m_vertexKeys[v].v];
        }
        if (anyUv) {
            m_mesh.uv0.resize(n);
            for (std::size_t v = 0; v < n; ++v)
                m_mesh.uv0[v] =
                    m_vertexKeys[v].vt != kNone ? m_uvs[m_vertexKeys[v].vt] : glm::vec2(0);
        }
        if (anyNormal) {
            if (!allNormals) m_mesh.computeNormals();
            m_mesh.normals.resize(n);
            for (std::size_t v = 0; v < n; ++v)
                if (m_vertexKeys[v].vn != kNone) m_mesh.normals[v] = m_normals[m_vertexKeys[v].vn];
        }
        if (m_mesh.submeshes.empty()) m_mesh.submeshes.push_back({});
    }

    std::string m_file;
    core::Diagnostics& m_diagnostics;
    ObjSideInfo* m_side;
    int m_errors = 0;
    int m_faces = 0; // `f` elements read so far
    Mesh m_mesh;
    std::vector<glm::vec3> m_positions;
    std::vector<glm::vec4> m_colors;
    std::vector<glm::vec2> m_uvs;
    std::vector<glm::vec3> m_normals;
    std::vector<CornerKey> m_vertexKeys;
    std::vector<std::uint32_t> m_nextVertex;
    std::vector<std::uint32_t> m_firstVertexOfPosition;
    std::vector<std::uint32_t> m_corners;
    std::string m_groupName, m_material, m_submeshName, m_submeshMaterial;
    std::uint32_t m_currentSubmesh = kNone;
};

/** Dedupes attribute values by bit pattern, numbering them in first-use order. */
template <class T> struct ValueTable {
    std::vector<T> values;
    std::unordered_map<std::string, std::uint32_t> index;
    std::uint32_t add(const T& value) {
        std::string key(reinterpret_cast<const char*>(&value), sizeof(T));
        auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(values.size()));
        if (inserted) values.push_back(value);
        return it->second;
    }
};

void appendFloat(std::string& out, float value) {
    char buffer[32];
    if (value == 0) value = 0; // "-0" would read back fine, but "0" is what other tools expect
    auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, r.ptr);
}

} // namespace

std::optional<Mesh> readObj(std::string_view text, const std::string& fileName,
                            core::Diagnostics& diagnostics, ObjSideInfo* sideInfo) {
    ObjParser parser(fileName, diagnostics, sideInfo);
    return parser.parse(text);
}

std::string writeObj(const Mesh& mesh, const ObjWriteOptions& options) {
    const Topology& topology = mesh.topology();
    const std::size_t n = mesh.vertexCount();
    const bool uvs = options.writeUvs && mesh.uv0.size() == n && n > 0;
    const bool normals = options.writeNormals && mesh.normals.size() == n && n > 0;
    const bool colors = options.writeColors && mesh.colors.size() == n && n > 0;

    std::string out;
    out.reserve(mesh.indices.size() * 24 + topology.pointCount() * 40);
    if (!options.header.empty()) out += "# " + options.header + "\n";
    if (!options.materialLibrary.empty()) out += "mtllib " + options.materialLibrary + "\n";

    // Positions: one per welded point, in point order (first use).
    std::vector<std::uint32_t> pointVertex(topology.pointCount(), kNone);
    for (std::size_t v = 0; v < n; ++v) {
        std::uint32_t p = topology.pointOfVertex(static_cast<std::uint32_t>(v));
        if (pointVertex[p] == kNone) pointVertex[p] = static_cast<std::uint32_t>(v);
    }
    for (std::uint32_t p = 0; p < topology.pointCount(); ++p) {
        const glm::vec3& q = topology.pointPosition(p);
        out += "v ";
        appendFloat(out, q.x);
        out += ' ';
        appendFloat(out, q.y);
        out += ' ';
        appendFloat(out, q.z);
        if (colors) {
            const glm::vec4& c = mesh.colors[pointVertex[p]];
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                appendFloat(out, c[k]);
            }
        }
        out += '\n';
    }
    std::vector<std::uint32_t> uvIndex, normalIndex;
    if (uvs) {
        ValueTable<glm::vec2> table;
        uvIndex.resize(n);
        for (std::size_t v = 0; v < n; ++v)
            uvIndex[v] = table.add(mesh.uv0[v]);
        for (const glm::vec2& t : table.values) {
            out += "vt ";
            appendFloat(out, t.x);
            out += ' ';
            appendFloat(out, t.y);
            out += '\n';
        }
    }
    if (normals) {
        ValueTable<glm::vec3> table;
        normalIndex.resize(n);
        for (std::size_t v = 0; v < n; ++v)
            normalIndex[v] = table.add(mesh.normals[v]);
        for (const glm::vec3& t : table.values) {
            out += "vn ";
            appendFloat(out, t.x);
            out += ' ';
            appendFloat(out, t.y);
            out += ' ';
            appendFloat(out, t.z);
            out += '\n';
        }
    }
    std::uint32_t currentSubmesh = kNone;
    std::string writtenMaterial;
    char buffer[16];
    auto appendIndex = [&](std::uint32_t i) {
        auto r = std::to_chars(buffer, buffer + sizeof buffer, i + 1);
        out.append(buffer, r.ptr);
    };
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        std::uint32_t s = t < mesh.triangleSubmesh.size() ? mesh.triangleSubmesh[t] : 0;
        if (s != currentSubmesh && s < mesh.submeshes.size()) {
            const Submesh& sub = mesh.submeshes[s];
            out += sub.name.empty() ? std::string("g\n") : "g " + sub.name + "\n";
            // A bare `usemtl` resets the material, so an unnamed material does not inherit the last
            // one.
            if (!sub.material.empty() || !writtenMaterial.empty())
                out += sub.material.empty() ? std::string("usemtl\n")
                                            : "usemtl " + sub.material + "\n";
            writtenMaterial = sub.material;
            currentSubmesh = s;
        }
        out += 'f';
        for (int k = 0; k < 3; ++k) {
            std::uint32_t v = mesh.indices[3 * t + k];
            out += ' ';
            if (v >= n) {
                out += '0'; // cannot happen for a valid mesh; keeps the writer total
                continue;
            }
            appendIndex(topology.pointOfVertex(v));
            if (uvs || normals) {
                out += '/';
                if (uvs) appendIndex(uvIndex[v]);
                if (normals) {
                    out += '/';
                    appendIndex(normalIndex[v]);
                }
            }
        }
        out += '\n';
    }
    return out;
}

bool saveObj(const Mesh& mesh, const std::string& path, core::Diagnostics& diagnostics,
             const ObjWriteOptions& options) {
    std::string error;
    if (!io::writeFileAtomically(path, writeObj(mesh, options), &error)) {
        diagnostics.error({path, 0, 0}, error);
        return false;
    }
    return true;
}

} // namespace kage::geometry
