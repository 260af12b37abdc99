#include "runtime/geometry/MeshImport.h"
#include "runtime/io/File.h"
#include "runtime/io/PackageFileSystem.h"

#include <cmath>

#include "runtime/core/Text.h"
#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/internal/MeshText.h"
#include "runtime/geometry/internal/ModelChecks.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <iostream>
#include <mutex>
#include <sstream>

namespace kage::geometry {

namespace {

using ReadMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

/**
 * OpenMesh's readers report on global streams (cerr by default). Kage silences them once and
 * instead checks what was read against the counts its own pre-checks parsed: a face OpenMesh
 * skipped shows up as a missing face. (Redirecting the streams instead leaks inside OpenMesh.)
 */
void silenceOpenMesh() {
    static const bool silenced = [] {
        ::omerr().disable();
        ::omlog().disable();
        ::omout().disable();
        return true;
    }();
    (void)silenced;
}

/** Line-by-line view of text with comment stripping, for the pre-checks. */
struct TextLines {
    std::vector<std::string_view> lines;
    explicit TextLines(std::string_view text) {
        std::size_t start = 0;
        while (start <= text.size()) {
            std::size_t end = text.find('\n', start);
            if (end == std::string_view::npos) end = text.size();
            lines.push_back(text.substr(start, end - start));
            if (end == text.size()) break;
            start = end + 1;
        }
    }
};

bool isInteger(std::string_view s, long long& value) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    auto r = std::from_chars(s.data(), s.data() + s.size(), value);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool isNumber(std::string_view s) {
    return core::parseDouble(s).has_value();
}

int columnOf(std::string_view line, std::string_view token) {
    return static_cast<int>(token.data() - line.data()) + 1;
}

/**
 * Checks an ASCII OFF file before OpenMesh reads it, because OpenMesh skips bad faces with a
 * message and no line number. Verifies the header, the counts against the file size, every
 * vertex line's numbers and every face's corner count and indices.
 */
bool precheckOff(std::string_view text, const std::string& file, core::Diagnostics& d,
                 std::string& cleaned, long long& expectedFaces, std::vector<FaceOrigin>& faces,
                 FaceOrigin& countsAt) {
    TextLines t(text);
    std::size_t i = 0;
    auto nextContent = [&](std::vector<std::string_view>& tokens) -> bool {
        while (i < t.lines.size()) {
            std::string_view line = t.lines[i++];
            std::size_t hash = line.find('#');
            if (hash != std::string_view::npos) line = line.substr(0, hash);
            tokens = core::splitTokens(line);
            if (!tokens.empty()) return true;
        }
        return false;
    };
    std::vector<std::string_view> tokens;
    if (!nextContent(tokens)) {
        d.error({file, 1, 1}, "empty OFF file");
        return false;
    }
    std::string_view header = tokens[0];
    int headerLine = static_cast<int>(i);
    if (header.size() < 3 || header.substr(header.size() - 3) != "OFF" ||
        header.find_first_not_of("STCN4nOF") != std::string_view::npos) {
        d.error({file, headerLine, 1},
                "expected an OFF header (`OFF`, `COFF`, `NOFF`, `STOFF`, ...), found `" +
                    std::string(header.substr(0, 40)) + "`");
        return false;
    }
    if (header.find('4') != std::string_view::npos || header.find('n') != std::string_view::npos) {
        d.error({file, headerLine, 1},
                "4D and n-dimensional OFF files are not meshes Kage can use");
        return false;
    }
    if (tokens.size() > 1 && tokens[1] == "BINARY") {
        // OpenMesh trusts a binary body's counts; Kage's assets are text, so refuse rather than
        // risk it.
        d.error({file, headerLine, columnOf(t.lines[i - 1], tokens[1])},
                "binary OFF is not supported; save the mesh as text OFF, PLY or OBJ");
        return false;
    }
    tokens.erase(tokens.begin());
    if (tokens.empty() && !nextContent(tokens)) {
        d.error({file, headerLine + 1, 1}, "missing the vertex, face and edge counts");
        return false;
    }
    int countLine = static_cast<int>(i);
    long long nv = 0, nf = 0;
    if (tokens.size() < 2 || !isInteger(tokens[0], nv) || !isInteger(tokens[1], nf) || nv < 0 ||
        nf < 0) {
        d.error({file, countLine, 1}, "expected `vertices faces edges` counts");
        return false;
    }
    countsAt = {countLine, columnOf(t.lines[i - 1], tokens[1]), -1, -1};
    // OpenMesh's OFF reader knows neither comments nor counts on the header line: it gets the
    // header, the counts on a line of their own, then the body with comments removed.
    cleaned.clear();
    cleaned.reserve(text.size() + 32);
    cleaned.append(header);
    cleaned += '\n';
    cleaned += std::to_string(nv) + " " + std::to_string(nf) + " 0\n";
    for (std::size_t l = i; l < t.lines.size(); ++l) {
        std::string_view line = t.lines[l];
        std::size_t hash = line.find('#');
        cleaned.append(line.substr(0, hash == std::string_view::npos ? line.size() : hash));
        cleaned += '\n';
    }
    expectedFaces = nf;
    // Every vertex and face takes at least one line: counts larger than the line count are lies.
    if (static_cast<std::size_t>(nv + nf) > t.lines.size()) {
        d.error({file, countLine, 1}, "the counts (" + std::to_string(nv) + " vertices, " +
                                          std::to_string(nf) +
                                          " faces) need more lines than the file has (" +
                                          std::to_string(t.lines.size()) + ")");
        return false;
    }
    for (long long v = 0; v < nv; ++v) {
        if (!nextContent(tokens)) {
            d.error({file, static_cast<int>(t.lines.size()), 1},
                    "file ends after " + std::to_string(v) + " of " + std::to_string(nv) +
                        " vertices");
            return false;
        }
        std::string_view line = t.lines[i - 1];
        if (tokens.size() < 3) {
            d.error({file, static_cast<int>(i), 1}, "a vertex needs x y z");
            return false;
        }
        for (std::string_view tok : tokens) {
            if (!detail::isFiniteFloat(tok)) {
                d.error({file, static_cast<int>(i), columnOf(line, tok)},
                        (isNumber(tok) ? "expected a finite 32-bit number, found `"
                                       : "expected a number, found `") +
                            std::string(tok.substr(0, 40)) + "`");
                return false;
            }
        }
    }
    for (long long f = 0; f < nf; ++f) {
        if (!nextContent(tokens)) {
            d.error({file, static_cast<int>(t.lines.size()), 1}, "file ends after " +
                                                                     std::to_string(f) + " of " +
                                                                     std::to_string(nf) + " faces");
            return false;
        }
        std::string_view line = t.lines[i - 1];
        faces.push_back({static_cast<int>(i), columnOf(line, tokens[0]), static_cast<int>(f), -1});
        long long n = 0;
        if (!isInteger(tokens[0], n) || n < 3) {
            d.error({file, static_cast<int>(i), columnOf(line, tokens[0])},
                    "a face starts with its corner count (3 or more), found `" +
                        std::string(tokens[0].substr(0, 40)) + "`");
            return false;
        }
        if (static_cast<long long>(tokens.size()) < n + 1) {
            d.error({file, static_cast<int>(i), 1},
                    "face lists " + std::to_string(tokens.size() - 1) + " of its " +
                        std::to_string(n) + " corners");
            return false;
        }
        for (long long k = 1; k <= n; ++k) {
            long long index = 0;
            if (!isInteger(tokens[k], index) || index < 0 || index >= nv) {
                d.error({file, static_cast<int>(i), columnOf(line, tokens[k])},
                        "vertex index `" + std::string(tokens[k].substr(0, 40)) +
                            "` is out of range (" + std::to_string(nv) + " vertices)");
                return false;
            }
            for (long long j = 1; j < k; ++j) {
                if (tokens[j] == tokens[k]) {
                    d.error({file, static_cast<int>(i), columnOf(line, tokens[k])},
                            "face uses vertex " + std::string(tokens[k]) + " twice");
                    return false;
                }
            }
        }
    }
    return true;
}

/** Bytes of a PLY scalar type, 0 when unknown. */
int plyTypeSize(std::string_view type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
        type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

/** What a PLY header declares, as far as the pre-check needs it. */
struct PlyHeader {
    bool ascii = false, binary = false, haveFormat = false;
    long long nv = -1, nf = 0; // vertex and face counts
    std::vector<std::string> elementOrder;
    std::size_t vertexProperties = 0, faceProperties = 0, vertexBytes = 0, faceMinBytes = 0;
    bool faceListFirst = false;
    std::string current;    // the element that the next `property` line belongs to
    std::size_t line = 1;   // index of the `end_header` line once the header is read
    FaceOrigin faceCountAt; // the `element face N` count
};

/** A `format` line: ascii, binary_little_endian or binary_big_endian, version 1.0. */
bool readPlyFormat(const std::vector<std::string_view>& tokens, int lineNumber,
                   const std::string& file, core::Diagnostics& d, PlyHeader& h) {
    if (tokens.size() != 3 || tokens[2] != "1.0" ||
        (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" &&
         tokens[1] != "binary_big_endian")) {
        d.error({file, lineNumber, 1},
                "expected `format ascii 1.0` (or binary_little_endian / binary_big_endian "
                "1.0)");
        return false;
    }
    h.ascii = tokens[1] == "ascii";
    h.binary = !h.ascii;
    h.haveFormat = true;
    return true;
}

/** An `element NAME COUNT` line: only `vertex` and `face`, each once, with a plausible count. */
bool readPlyElement(const std::vector<std::string_view>& tokens, std::string_view rawLine,
                    int lineNumber, std::size_t fileSize, const std::string& file,
                    core::Diagnostics& d, PlyHeader& h) {
    long long count = 0;
    if (tokens.size() < 3 || !isInteger(tokens[2], count) || count < 0) {
        d.error({file, lineNumber, 1}, "expected `element NAME COUNT`");
        return false;
    }
    // Each element takes at least a byte: a count above the file size cannot be honest.
    if (static_cast<std::size_t>(count) > fileSize) {
        d.error({file, lineNumber, columnOf(rawLine, tokens[2])},
                "element count " + std::to_string(count) + " is larger than the file");
        return false;
    }
    h.current = std::string(tokens[1]);
    if (h.current != "vertex" && h.current != "face") {
        d.error({file, lineNumber, columnOf(rawLine, tokens[1])},
                "unsupported PLY element `" + h.current.substr(0, 40) +
                    "` (Kage reads `vertex` and `face`)");
        return false;
    }
    if (std::find(h.elementOrder.begin(), h.elementOrder.end(), h.current) !=
        h.elementOrder.end()) {
        d.error({file, lineNumber, 1}, "element `" + h.current + "` declared twice");
        return false;
    }
    h.elementOrder.push_back(h.current);
    if (h.current == "vertex") h.nv = count;
    if (h.current == "face") {
        h.nf = count;
        h.faceCountAt = {lineNumber, columnOf(rawLine, tokens[2]), -1, -1};
    }
    return true;
}

/**
 * A `property` line. OpenMesh's reader trusts the header (a property outside an element crashes
 * it), so only well-formed vertex and face properties of known types get through.
 */
bool readPlyProperty(const std::vector<std::string_view>& tokens, std::string_view rawLine,
                     int lineNumber, const std::string& file, core::Diagnostics& d, PlyHeader& h) {
    int column = columnOf(rawLine, tokens[0]);
    if (h.current.empty()) {
        d.error({file, lineNumber, column}, "`property` before any `element`");
        return false;
    }
    bool list = tokens.size() >= 2 && tokens[1] == "list";
    std::size_t expected = list ? 5 : 3;
    if (tokens.size() != expected) {
        d.error({file, lineNumber, column},
                list ? "expected `property list COUNT_TYPE ITEM_TYPE NAME`"
                     : "expected `property TYPE NAME`");
        return false;
    }
    for (std::size_t k = list ? 2 : 1; k + 1 < expected; ++k) {
        int size = plyTypeSize(tokens[k]);
        if (size == 0 || (list && k == 2 && tokens[k].find("float") != std::string_view::npos) ||
            (list && k == 2 && tokens[k] == "double")) {
            d.error({file, lineNumber, columnOf(rawLine, tokens[k])},
                    "unknown PLY type `" + std::string(tokens[k].substr(0, 40)) + "`");
            return false;
        }
    }
    if (h.current == "vertex") {
        if (list) {
            d.error({file, lineNumber, column}, "list properties on vertices are not supported");
            return false;
        }
        ++h.vertexProperties;
        h.vertexBytes += static_cast<std::size_t>(plyTypeSize(tokens[1]));
    }
    if (h.current == "face") {
        if (list) {
            h.faceListFirst = h.faceListFirst || h.faceProperties == 0;
            h.faceMinBytes += static_cast<std::size_t>(plyTypeSize(tokens[2]));
        } else {
            h.faceMinBytes += static_cast<std::size_t>(plyTypeSize(tokens[1]));
        }
        ++h.faceProperties;
    }
    return true;
}

/** Reads the header up to `end_header`, checking each line; h.line ends on `end_header`. */
bool readPlyHeader(const TextLines& t, std::size_t fileSize, const std::string& file,
                   core::Diagnostics& d, PlyHeader& h) {
    if (t.lines.empty() || core::trim(t.lines[0]) != "ply") {
        d.error({file, 1, 1}, "expected `ply` on the first line");
        return false;
    }
    for (h.line = 1; h.line < t.lines.size(); ++h.line) {
        std::string_view l = core::trim(t.lines[h.line]);
        auto tokens = core::splitTokens(l);
        if (tokens.empty()) continue;
        if (tokens[0] == "end_header") break;
        if (tokens[0] == "comment" || tokens[0] == "obj_info") continue;
        const int lineNumber = static_cast<int>(h.line + 1);
        for (char c : l)
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') {
                d.error({file, lineNumber, 1}, "control character in the PLY header");
                return false;
            }
        bool ok = true;
        if (tokens[0] == "format") {
            ok = readPlyFormat(tokens, lineNumber, file, d, h);
        } else if (tokens[0] == "element") {
            ok = readPlyElement(tokens, t.lines[h.line], lineNumber, fileSize, file, d, h);
        } else if (tokens[0] == "property") {
            ok = readPlyProperty(tokens, t.lines[h.line], lineNumber, file, d, h);
        } else {
            d.error({file, lineNumber, 1},
                    "unknown PLY header keyword `" + std::string(tokens[0].substr(0, 40)) + "`");
            ok = false;
        }
        if (!ok) return false;
    }
    if (h.line >= t.lines.size()) {
        d.error({file, static_cast<int>(t.lines.size()), 1}, "missing `end_header`");
        return false;
    }
    return true;
}

/** The header as a whole: a format, vertices with x y z, faces led by their index list. */
bool checkPlyElements(const PlyHeader& h, const std::string& file, core::Diagnostics& d) {
    const int lineNumber = static_cast<int>(h.line + 1);
    if (!h.haveFormat || h.nv < 0) {
        d.error({file, lineNumber, 1}, h.haveFormat ? "no `element vertex` in the header"
                                                    : "no `format` line in the header");
        return false;
    }
    if (h.vertexProperties < 3) {
        d.error({file, lineNumber, 1}, "vertices need at least x, y and z properties");
        return false;
    }
    if (h.nf > 0 && !h.faceListFirst) {
        d.error({file, lineNumber, 1}, "faces need a `property list ... vertex_indices` first");
        return false;
    }
    return true;
}

/**
 * A binary body must at least hold every vertex and every face's fixed part: a shorter one is
 * truncated.
 */
bool checkPlyBinaryBodySize(std::string_view text, const TextLines& t, const PlyHeader& h,
                            const std::string& file, core::Diagnostics& d) {
    std::size_t bodyStart = 0;
    for (std::size_t l = 0; l <= h.line; ++l)
        bodyStart += t.lines[l].size() + 1;
    std::size_t body = text.size() > bodyStart ? text.size() - bodyStart : 0;
    unsigned long long need = static_cast<unsigned long long>(h.nv) * h.vertexBytes +
                              static_cast<unsigned long long>(h.nf) * h.faceMinBytes;
    if (need > body) {
        d.error({file, static_cast<int>(h.line + 1), 1},
                "binary body is truncated: " + std::to_string(body) + " bytes for at least " +
                    std::to_string(need) + " needed");
        return false;
    }
    return true;
}

/** An ASCII body with vertices then faces: every vertex value a number, every face index in
 *  range. */
bool checkPlyAsciiBody(const TextLines& t, const PlyHeader& h, const std::string& file,
                       core::Diagnostics& d, std::vector<FaceOrigin>& faces) {
    const long long nv = h.nv, nf = h.nf;
    std::size_t body = h.line + 1;
    std::size_t faceStart = body + static_cast<std::size_t>(nv);
    if (faceStart + static_cast<std::size_t>(nf) > t.lines.size() + 1) {
        d.error({file, static_cast<int>(t.lines.size()), 1},
                "file ends before its " + std::to_string(nv) + " vertices and " +
                    std::to_string(nf) + " faces");
        return false;
    }
    for (std::size_t v = body; v < faceStart; ++v) {
        auto tokens = core::splitTokens(t.lines[v]);
        if (tokens.size() < h.vertexProperties) {
            d.error({file, static_cast<int>(v + 1), 1},
                    "vertex has " + std::to_string(tokens.size()) + " of its " +
                        std::to_string(h.vertexProperties) + " values");
            return false;
        }
        for (std::string_view tok : tokens)
            if (!detail::isFiniteFloat(tok)) {
                d.error({file, static_cast<int>(v + 1), columnOf(t.lines[v], tok)},
                        (isNumber(tok) ? "expected a finite 32-bit number, found `"
                                       : "expected a number, found `") +
                            std::string(tok.substr(0, 40)) + "`");
                return false;
            }
    }
    for (long long f = 0; f < nf; ++f) {
        std::size_t l = faceStart + static_cast<std::size_t>(f);
        if (l >= t.lines.size()) {
            d.error({file, static_cast<int>(t.lines.size()), 1}, "file ends after " +
                                                                     std::to_string(f) + " of " +
                                                                     std::to_string(nf) + " faces");
            return false;
        }
        auto tokens = core::splitTokens(t.lines[l]);
        if (!tokens.empty())
            faces.push_back({static_cast<int>(l + 1), columnOf(t.lines[l], tokens[0]),
                             static_cast<int>(f), -1});
        long long n = 0;
        if (tokens.empty() || !isInteger(tokens[0], n) || n < 3 ||
            static_cast<long long>(tokens.size()) < n + 1) {
            d.error({file, static_cast<int>(l + 1), 1},
                    "a face is its corner count (3 or more) followed by that many vertex indices");
            return false;
        }
        for (long long k = 1; k <= n; ++k) {
            long long index = 0;
            if (!isInteger(tokens[k], index) || index < 0 || index >= nv) {
                d.error({file, static_cast<int>(l + 1), columnOf(t.lines[l], tokens[k])},
                        "vertex index `" + std::string(tokens[k].substr(0, 40)) +
                            "` is out of range (" + std::to_string(nv) + " vertices)");
                return false;
            }
        }
    }
    return true;
}

/**
 * Checks a PLY header (and an ASCII body's face indices) before OpenMesh reads it: OpenMesh
 * trusts element counts (a huge count is a huge allocation) and skips bad faces silently.
 */
bool precheckPly(std::string_view text, const std::string& file, core::Diagnostics& d,
                 long long& expectedFaces, std::vector<FaceOrigin>& faces, FaceOrigin& countsAt) {
    // The header is text in every PLY; the body only in an ASCII one.
    std::size_t headerEnd = text.find("end_header");
    headerEnd = headerEnd == std::string_view::npos ? text.size() : text.find('\n', headerEnd);
    if (headerEnd == std::string_view::npos) headerEnd = text.size();
    if (!detail::checkMeshText(text, file, d, 0, headerEnd, true)) return false;
    TextLines t(text);
    PlyHeader h;
    if (!readPlyHeader(t, text.size(), file, d, h) || !checkPlyElements(h, file, d)) return false;
    if (h.ascii && !detail::checkMeshText(text, file, d, headerEnd)) return false;
    if (h.binary && !checkPlyBinaryBodySize(text, t, h, file, d)) return false;
    expectedFaces = h.nf;
    countsAt = h.faceCountAt.line > 0 ? h.faceCountAt
                                      : FaceOrigin{static_cast<int>(h.line + 1), 1, -1, -1};
    // ASCII body with vertices then faces (the common layout): check every face index.
    if (h.ascii && h.faceListFirst && h.elementOrder.size() >= 2 && h.elementOrder[0] == "vertex" &&
        h.elementOrder[1] == "face")
        return checkPlyAsciiBody(t, h, file, d, faces);
    return true;
}

/** Where an OpenMesh-read file's faces and face count were written. */
struct OpenMeshOrigins {
    std::vector<FaceOrigin> faces; // one per face, in file order (empty when not known)
    FaceOrigin countsAt;
};

/** PLY and OFF through OpenMesh's readers, then fan-triangulated into a Mesh. */
std::optional<Mesh> readWithOpenMesh(const std::string& raw, const std::string& ext,
                                     const std::string& file, core::Diagnostics& d,
                                     std::vector<FaceOrigin>& triangleOrigins,
                                     FaceOrigin& countsAt) {
    // A UTF-16 file is refused by its byte-order mark; a UTF-8 one's is skipped.
    if (!detail::checkMeshText(raw, file, d, 0, 0)) return std::nullopt;
    std::string withoutMark;
    if (detail::withoutByteOrderMark(raw).size() != raw.size())
        withoutMark = std::string(detail::withoutByteOrderMark(raw));
    const std::string& bytes = withoutMark.empty() ? raw : withoutMark;
    long long expectedFaces = -1;
    std::string cleaned;
    OpenMeshOrigins origins;
    if (ext == ".off") {
        // `OFF BINARY` is refused by the pre-check with a better reason than its bytes give.
        std::string_view firstLine = std::string_view(bytes).substr(0, bytes.find('\n'));
        if (firstLine.find("BINARY") == std::string_view::npos &&
            !detail::checkMeshText(bytes, file, d))
            return std::nullopt;
        if (!precheckOff(bytes, file, d, cleaned, expectedFaces, origins.faces, origins.countsAt))
            return std::nullopt;
    }
    if (ext == ".ply" &&
        !precheckPly(bytes, file, d, expectedFaces, origins.faces, origins.countsAt))
        return std::nullopt;
    countsAt = origins.countsAt;

    ReadMesh om;
    om.request_vertex_normals();
    om.request_vertex_colors();
    om.request_vertex_texcoords2D();
    OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal |
                                    OpenMesh::IO::Options::VertexColor |
                                    OpenMesh::IO::Options::VertexTexCoord;
    bool ok = false;
    {
        static std::mutex readerMutex; // OpenMesh's IO manager is a shared singleton
        std::lock_guard<std::mutex> lock(readerMutex);
        silenceOpenMesh();
        std::istringstream in(ext == ".off" ? cleaned : bytes, std::ios::binary);
        try {
            ok = OpenMesh::IO::read_mesh(om, in, ext, options);
        } catch (const std::exception& e) {
            d.error({file, 0, 0}, std::string("reader failed: ") + e.what());
            return std::nullopt;
        }
    }
    if (!ok) {
        d.error({file, 0, 0}, "OpenMesh could not read this " + ext.substr(1) + " file");
        return std::nullopt;
    }
    if (expectedFaces >= 0 && static_cast<long long>(om.n_faces()) != expectedFaces) {
        d.error({file, 0, 0}, "read " + std::to_string(om.n_faces()) + " of the " +
                                  std::to_string(expectedFaces) +
                                  " faces the header declares (faces with repeated or invalid "
                                  "vertex indices are refused)");
        return std::nullopt;
    }

    Mesh mesh;
    mesh.submeshes.push_back({});
    const std::size_t n = om.n_vertices();
    mesh.positions.resize(n);
    for (auto v : om.vertices()) {
        const auto& p = om.point(v);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
            d.error({file, 0, 0},
                    "vertex " + std::to_string(v.idx()) + " has a non-finite coordinate");
            return std::nullopt;
        }
        mesh.positions[v.idx()] = {p[0], p[1], p[2]};
    }
    if (options.vertex_has_normal()) {
        mesh.normals.resize(n);
        for (auto v : om.vertices()) {
            const auto& q = om.normal(v);
            mesh.normals[v.idx()] = {q[0], q[1], q[2]};
        }
    }
    if (options.vertex_has_texcoord()) {
        mesh.uv0.resize(n);
        for (auto v : om.vertices()) {
            const auto& q = om.texcoord2D(v);
            mesh.uv0[v.idx()] = {q[0], q[1]};
        }
    }
    if (options.vertex_has_color()) {
        mesh.colors.resize(n);
        for (auto v : om.vertices()) {
            const auto& c = om.color(v);
            mesh.colors[v.idx()] = {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f};
        }
    }
    // OpenMesh keeps the file's face order (a face on a non-manifold edge gets copies of its
    // points, not a new place), so face f is the file's face f.
    const bool facesKnown = origins.faces.size() == om.n_faces();
    for (auto f : om.faces()) {
        std::vector<std::uint32_t> corners;
        for (auto v : om.fv_range(f))
            corners.push_back(static_cast<std::uint32_t>(v.idx()));
        FaceOrigin origin =
            facesKnown ? origins.faces[std::size_t(f.idx())] : FaceOrigin{0, 0, f.idx(), -1};
        for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
            mesh.addTriangle(corners[0], corners[i], corners[i + 1], 0);
            triangleOrigins.push_back(origin);
        }
    }
    if (!mesh.normals.empty()) {
        // Some writers leave normals at zero; give those a computed one rather than a broken one.
        bool anyZero = std::any_of(mesh.normals.begin(), mesh.normals.end(),
                                   [](const glm::vec3& q) { return q == glm::vec3(0); });
        if (anyZero) {
            std::vector<glm::vec3> kept = mesh.normals;
            mesh.computeNormals();
            for (std::size_t v = 0; v < n; ++v)
                if (kept[v] != glm::vec3(0)) mesh.normals[v] = kept[v];
        }
    }
    return mesh;
}

glm::mat3 normalMatrix(const glm::mat4& m) {
    return glm::transpose(glm::inverse(glm::mat3(m)));
}

} // namespace

MeshFormat meshFormatOf(const std::filesystem::path& path) {
    std::string ext = lowerExtension(path);
    if (ext == ".obj") return MeshFormat::Obj;
    if (ext == ".ply") return MeshFormat::Ply;
    if (ext == ".off") return MeshFormat::Off;
    if (ext == ".gltf") return MeshFormat::Gltf;
    if (ext == ".glb") return MeshFormat::Glb;
    return MeshFormat::Unknown;
}

Mesh ImportedModel::flatten() const {
    Mesh out;
    auto addTransformed = [&](const Mesh& source, const glm::mat4& world, bool transform) {
        if (!transform) {
            out.append(source);
            return;
        }
        Mesh copy = source;
        glm::mat3 nm = normalMatrix(world);
        for (glm::vec3& p : copy.positions)
            p = glm::vec3(world * glm::vec4(p, 1.0f));
        for (glm::vec3& q : copy.normals) {
            glm::vec3 t = nm * q;
            float length = glm::length(t);
            q = length > 0 ? t / length : q;
        }
        for (glm::vec4& t : copy.tangents) {
            glm::vec3 d = glm::mat3(world) * glm::vec3(t);
            float length = glm::length(d);
            if (length > 0) t = glm::vec4(d / length, t.w);
        }
        // A mirroring transform turns triangles inside out; swap two corners to keep them outward.
        if (glm::determinant(glm::mat3(world)) < 0)
            for (std::size_t i = 0; i + 2 < copy.indices.size(); i += 3)
                std::swap(copy.indices[i + 1], copy.indices[i + 2]);
        out.append(copy);
    };
    bool anyInstance = false;
    for (const ImportedNode& node : nodes) {
        if (node.mesh < 0 || node.mesh >= static_cast<int>(meshes.size())) continue;
        anyInstance = true;
        addTransformed(meshes[node.mesh], node.world, node.skin < 0);
    }
    if (!anyInstance)
        for (const Mesh& m : meshes)
            out.append(m);
    if (out.submeshes.empty()) out.submeshes.push_back({});
    return out;
}

std::optional<ImportedModel> importModel(const std::filesystem::path& path,
                                         core::Diagnostics& diagnostics,
                                         const std::string& displayName) {
    const std::string file = displayName.empty() ? path.string() : displayName;
    MeshFormat format = meshFormatOf(path);
    if (format == MeshFormat::Unknown) {
        diagnostics.error({file, 0, 0}, "unknown mesh format `" + path.extension().string() +
                                            "` (supported: .obj, .ply, .off, .gltf, .glb)");
        return std::nullopt;
    }
    auto bytes = io::readTextFile(path.string(), kMaxMeshFileBytes, diagnostics, {file, 0, 0});
    if (!bytes) return std::nullopt;
    return importModelFromBytes(*bytes, format, file, diagnostics, path.parent_path().string(),
                                path.stem().string());
}

std::optional<ImportedModel> importModelFromBytes(const std::string& bytes, MeshFormat format,
                                                  const std::string& file,
                                                  core::Diagnostics& diagnostics,
                                                  const std::string& baseDir,
                                                  const std::string& meshName) {
    if (bytes.size() > kMaxMeshFileBytes) {
        diagnostics.error({file, 0, 0}, "file is larger than the mesh size limit");
        return std::nullopt;
    }
    try {
        if (format == MeshFormat::Gltf || format == MeshFormat::Glb) {
            auto model = readGltf(bytes, format == MeshFormat::Glb, baseDir, file, diagnostics);
            if (!model) return std::nullopt;
            model->file = file;
            if (!detail::checkModel(*model, diagnostics)) return std::nullopt;
            return model;
        }
        if (format == MeshFormat::Unknown) {
            diagnostics.error({file, 0, 0}, "unknown mesh format");
            return std::nullopt;
        }
        ImportedModel model;
        model.file = file;
        std::optional<Mesh> mesh;
        std::vector<FaceOrigin> origins;
        if (format == MeshFormat::Obj) {
            ObjSideInfo side;
            mesh = readObj(bytes, file, diagnostics, &side);
            model.materialLibraries = side.materialLibraries;
            origins = std::move(side.triangleOrigins);
            model.noTrianglesAt = side.firstNonTriangle;
        } else {
            mesh = readWithOpenMesh(bytes, format == MeshFormat::Ply ? ".ply" : ".off", file,
                                    diagnostics, origins, model.noTrianglesAt);
        }
        if (!mesh) return std::nullopt;
        if (std::string problem = mesh->validate(); !problem.empty()) {
            diagnostics.error({file, 0, 0},
                              "internal: reader produced an invalid mesh: " + problem);
            return std::nullopt;
        }
        for (const Submesh& s : mesh->submeshes)
            if (!s.material.empty() &&
                std::none_of(model.materials.begin(), model.materials.end(),
                             [&](const ImportedMaterial& m) { return m.name == s.material; })) {
                ImportedMaterial material;
                material.name = s.material;
                model.materials.push_back(std::move(material));
            }
        if (origins.size() != mesh->triangleCount()) origins.clear();
        model.triangleOrigins.push_back(std::move(origins));
        model.meshNames.push_back(meshName);
        model.meshes.push_back(std::move(*mesh));
        if (!detail::checkModel(model, diagnostics)) return std::nullopt;
        return model;
    } catch (const std::bad_alloc&) {
        diagnostics.error({file, 0, 0}, "out of memory while reading the mesh");
    } catch (const std::exception& e) {
        diagnostics.error({file, 0, 0}, e.what());
    }
    return std::nullopt;
}

std::optional<Mesh> importMesh(const std::filesystem::path& path, core::Diagnostics& diagnostics,
                               const std::string& displayName, ImportedModel* modelOut) {
    std::optional<ImportedModel> model = importModel(path, diagnostics, displayName);
    if (!model) return std::nullopt;
    Mesh mesh = model->flatten();
    if (!detail::checkFlattened(*model, mesh, diagnostics)) return std::nullopt;
    if (modelOut) *modelOut = std::move(*model);
    return mesh;
}

std::optional<std::filesystem::path>
resolvePackagePath(const std::string& packagePath,
                   const std::vector<std::filesystem::path>& packageRoots,
                   core::Diagnostics& diagnostics) {
    // The package file system owns the rules (no absolute paths, no `..`, no escape by links).
    io::PackageFileSystem files;
    for (const auto& root : packageRoots)
        files.addRoot(root.string());
    std::string error;
    auto file = files.tryResolve(packagePath, &error);
    if (!file) {
        diagnostics.error({packagePath, 0, 0}, error);
        return std::nullopt;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(*file, ec)) {
        diagnostics.error({packagePath, 0, 0}, "no such mesh in package `" +
                                                   io::PackageFileSystem::packageOf(packagePath) +
                                                   "`");
        return std::nullopt;
    }
    return std::filesystem::path(*file);
}

std::optional<Mesh> importPackageMesh(const std::string& packagePath,
                                      const std::vector<std::filesystem::path>& packageRoots,
                                      core::Diagnostics& diagnostics) {
    std::optional<std::filesystem::path> path =
        resolvePackagePath(packagePath, packageRoots, diagnostics);
    if (!path) return std::nullopt;
    return importMesh(*path, diagnostics, packagePath);
}

} // namespace kage::geometry
