// `kage cut`: cut a mesh file by a plane into capped pieces written as OBJ. All the work is in
// kage_cutting; this file parses, cuts once (or N times with --bench), times it and prints.

#include "runtime/app/Command.h"
#include "runtime/core/Error.h"
#include "runtime/core/Text.h"
#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

using namespace kage;
using namespace kage::app;

namespace {

const char* kUsage =
    R"(usage: kage cut MESH --plane px,py,pz,nx,ny,nz --out DIR [--uv-region u0,v0,u1,v1]
                [--fixed-point x,y,z] [--report json] [--bench N]

Cuts MESH (.obj .ply .off .gltf .glb) by the infinite plane through point (px,py,pz) with
normal (nx,ny,nz) (any non-zero length), both in the mesh's coordinates, and writes every
piece as DIR/piece_0.obj, piece_1.obj, ...: first the pieces on the side the normal points
to, then the others, each side by descending volume. Each piece is closed when the input is;
the cut surface is triangulated once (holes included: the wall of a tube, a hollow box),
faces outward on both sides and takes its UVs from the reserved texture rectangle.
Pieces of an earlier cut left in DIR (piece_N.obj files whose first line is the
`# Kage cut piece N of ...` header this command writes) beyond the new ones are removed;
no other file in DIR is touched.

  --uv-region u0,v0,u1,v1  texture rectangle for the cut surface (default 0,0,0.03,0.03);
                           the surface is scaled uniformly into it; finite as 32-bit
                           floats, with u0 < u1 and v0 < v1
  --fixed-point x,y,z      the object's fixed point: the piece holding it stays static
  --report json            print one JSON object: pieces (triangles, vertices, closed,
                           volume, mass, holds_fixed_point, side), input_volume, cap_loops,
                           holes, open_chains, notes, warnings and ms (the time of the cut
                           in memory, file I/O excluded)
  --bench N                cut N times (N >= 1) with one cutter, to time the cut; the
                           report's ms is then the steady time (median of the cuts after
                           the first; the first when N is 1), first_ms the first cut (with
                           its cold allocations) and bench_cuts N (without --report, one
                           line with ms and first_ms). The pieces written are those of the
                           first cut (every cut gives the same)

The mesh is cut once unless --bench is given. A plane that misses the mesh gives one piece,
the input. A piece is reported closed only when it is watertight and consistently oriented
(its volume is then the written file's); an input that is not consistently oriented,
inside out or self-intersecting where the plane cuts it gives `file: warning: ...` with a
triangle and a position, and the pieces it leaves open are reported open. A mesh that cannot
be cut (for example a non-manifold edge) gives file: error: message and exit 1; bad usage
(a plane normal that is zero, not finite or whose length overflows, a UV region that is not
finite and ordered) exit 2.
)";

std::vector<double> parseList(const std::string& text, std::size_t count, const char* option) {
    std::vector<double> values;
    std::stringstream stream(text);
    std::string part;
    while (std::getline(stream, part, ',')) {
        std::optional<double> v = core::parseDouble(part);
        if (!v || !std::isfinite(*v))
            throw UsageError{std::string(option) + " takes " + std::to_string(count) +
                             " comma-separated numbers, not `" + text + "`"};
        values.push_back(*v);
    }
    if (values.size() != count || (!text.empty() && text.back() == ','))
        throw UsageError{std::string(option) + " takes " + std::to_string(count) +
                         " comma-separated numbers, not `" + text + "`"};
    return values;
}

/**
 * What `ms` in the report measures: the cut of the mesh in memory to render-ready pieces (caps,
 * piece separation and mass properties included; file I/O and the adjacency index, which a
 * cuttable object builds once, excluded). Without --bench that is the one cut the command does.
 * With --bench N it is the time a game sees on every cut after the first: the median of the
 * cuts by one PlaneCutter after the first. The first cut of a process also pays for first-touch
 * page faults of the cutter's scratch buffers and the allocator growing its heap; that time is
 * `first_ms`.
 */
struct CutTiming {
    cutting::CutResult result;
    double firstMs = 0;
    double steadyMs = 0; // firstMs when there is one cut
};

CutTiming timeCut(const geometry::Mesh& mesh, const geometry::Topology& topology,
                  const cutting::CutPlane& plane, const cutting::CutOptions& options,
                  long long cuts) {
    using Clock = std::chrono::steady_clock;
    auto msSince = [](Clock::time_point start) {
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    cutting::PlaneCutter cutter;
    CutTiming timing;
    Clock::time_point start = Clock::now();
    timing.result = cutter.cut(mesh, topology, plane, options);
    timing.firstMs = timing.steadyMs = msSince(start);
    if (!timing.result.ok || cuts < 2) return timing;
    // The same input gives the same result: the later cuts only time it.
    std::vector<double> times;
    for (long long i = 1; i < cuts; ++i) {
        start = Clock::now();
        cutting::CutResult again = cutter.cut(mesh, topology, plane, options);
        times.push_back(msSince(start));
        if (!again.ok) break;
    }
    std::sort(times.begin(), times.end());
    timing.steadyMs = times[times.size() / 2];
    return timing;
}

std::string pieceName(std::size_t i) {
    return "piece_" + std::to_string(i) + ".obj";
}

/** The header line written at the top of piece i of `path` (saveObj prefixes "# "). */
std::string pieceHeader(std::size_t i, const std::string& path) {
    return "Kage cut piece " + std::to_string(i) + " of " + path;
}

/**
 * Removes the pieces of an earlier cut that the new one (with `count` pieces) does not
 * overwrite: files piece_N.obj, N >= count, whose first line is this command's header for
 * piece N. Anything else in the folder (other names, or a piece_N.obj that does not start with
 * the header) is left alone. Returns the first failure, or "".
 */
std::string removeStalePieces(const std::filesystem::path& folder, std::size_t count) {
    static const std::regex kName("piece_(0|[1-9][0-9]{0,8})\\.obj");
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        std::smatch m;
        if (!std::regex_match(name, m, kName) || !entry.is_regular_file(ec)) continue;
        const std::size_t index = std::stoul(m[1].str());
        if (index < count) continue;
        std::ifstream in(entry.path());
        std::string first;
        std::getline(in, first);
        const std::string prefix = "# Kage cut piece " + std::to_string(index) + " of ";
        if (first.rfind(prefix, 0) != 0) continue;
        in.close();
        if (!std::filesystem::remove(entry.path(), ec) && ec)
            return entry.path().string() + ": cannot remove the stale piece: " + ec.message();
    }
    if (ec) return folder.string() + ": cannot list the folder: " + ec.message();
    return {};
}

int run(Arguments& args) {
    std::optional<std::string> planeText = args.value("--plane");
    std::optional<std::string> outText = args.value("--out");
    std::optional<std::string> uvText = args.value("--uv-region");
    std::optional<std::string> fixedText = args.value("--fixed-point");
    std::optional<std::string> report = args.value("--report");
    std::optional<std::string> benchText = args.value("--bench");
    std::vector<std::string> rest = args.positionals();
    if (rest.empty()) throw UsageError{"missing MESH"};
    if (rest.size() > 1) throw UsageError{"unexpected argument `" + rest[1] + "`"};
    if (!planeText) throw UsageError{"missing --plane px,py,pz,nx,ny,nz"};
    if (!outText) throw UsageError{"missing --out DIR"};
    if (report && *report != "json")
        throw UsageError{"--report takes `json`, not `" + *report + "`"};
    const bool json = report.has_value();
    long long cuts = 1;
    if (benchText) {
        std::optional<long long> parsed = core::parseInteger(*benchText);
        if (!parsed || *parsed < 1 || *parsed > 1000000)
            throw UsageError{"--bench takes a whole number of cuts >= 1, not `" + *benchText + "`"};
        cuts = *parsed;
    }
    const std::string path = rest[0];

    std::vector<double> p = parseList(*planeText, 6, "--plane");
    cutting::CutPlane plane{{p[0], p[1], p[2]}, {p[3], p[4], p[5]}};
    const double normalLength = glm::length(plane.normal);
    if (!(normalLength > 0) || !std::isfinite(normalLength))
        throw UsageError{"--plane needs a non-zero normal whose length is finite, not `" +
                         *planeText + "`"};
    cutting::CutOptions options;
    if (uvText) {
        std::vector<double> r = parseList(*uvText, 4, "--uv-region");
        // UVs are 32-bit floats: the rectangle must be finite and ordered as floats (1e308 is a
        // double but an infinite float, 1e-50 and 2e-50 are both float 0), its size too.
        const glm::vec2 lo{float(r[0]), float(r[1])}, hi{float(r[2]), float(r[3])};
        const glm::vec2 size = hi - lo;
        if (!std::isfinite(lo.x) || !std::isfinite(lo.y) || !std::isfinite(hi.x) ||
            !std::isfinite(hi.y) || !std::isfinite(size.x) || !std::isfinite(size.y))
            throw UsageError{"--uv-region needs numbers that are finite as 32-bit floats, not `" +
                             *uvText + "`"};
        if (!(lo.x < hi.x) || !(lo.y < hi.y))
            throw UsageError{"--uv-region needs u0 < u1 and v0 < v1, not `" + *uvText + "`"};
        options.capUvRegion = {lo, hi};
    }
    if (fixedText) {
        std::vector<double> f = parseList(*fixedText, 3, "--fixed-point");
        options.fixedPoint = glm::dvec3(f[0], f[1], f[2]);
    }
    if (geometry::meshFormatOf(path) == geometry::MeshFormat::Unknown)
        throw UsageError{"MESH must be .obj, .ply, .off, .gltf or .glb: `" + path + "`"};

    core::Diagnostics diagnostics;
    geometry::ImportedModel model; // where each triangle was written, to locate a refusal
    std::optional<geometry::Mesh> mesh = geometry::importMesh(path, diagnostics, {}, &model);
    if (!diagnostics.empty()) std::cerr << diagnostics.toString();
    if (!mesh) return kExitBadInput;
    // A mesh the cutter cannot take is refused at the first offending face (file:line:col).
    if (core::Diagnostics manifold;
        geometry::reportNonManifoldEdge(model, *mesh, manifold, /*asError=*/true)) {
        std::cerr << manifold.toString();
        return kExitBadInput;
    }
    if (std::string problem = mesh->validate(); !problem.empty()) {
        std::cerr << path << ": error: " << problem << "\n";
        return kExitBadInput;
    }

    // Every written corner is v/vt/vn: meshes without normals get smooth ones and meshes without
    // UVs get (0, 0), so only the cap's UVs carry information there.
    if (mesh->normals.empty()) mesh->computeNormals();
    if (mesh->uv0.empty()) mesh->uv0.assign(mesh->vertexCount(), glm::vec2(0.0f));

    // The adjacency index is built once per mesh (a cuttable object keeps it), outside the cut's
    // time.
    std::shared_ptr<const geometry::Topology> topology = mesh->sharedTopology();
    CutTiming timing = timeCut(*mesh, *topology, plane, options, cuts);
    cutting::CutResult result = std::move(timing.result);
    const double ms = timing.steadyMs;
    if (!result.ok) {
        std::cerr << path << ": error: " << result.error << "\n";
        return kExitBadInput;
    }
    for (const std::string& warning : result.warnings)
        std::cerr << path << ": warning: " << warning << "\n";
    for (const std::string& note : result.notes)
        std::cerr << path << ": note: " << note << "\n";

    std::error_code ec;
    std::filesystem::create_directories(*outText, ec);
    if (ec) {
        std::cerr << *outText << ": error: cannot create the folder: " << ec.message() << "\n";
        return kExitBadInput;
    }
    for (std::size_t i = 0; i < result.pieces.size(); ++i) {
        geometry::ObjWriteOptions write;
        write.header = pieceHeader(i, path);
        std::string file = (std::filesystem::path(*outText) / pieceName(i)).string();
        if (!geometry::saveObj(result.pieces[i].mesh, file, diagnostics, write)) {
            std::cerr << diagnostics.toString();
            return kExitBadInput;
        }
    }
    if (std::string problem = removeStalePieces(*outText, result.pieces.size()); !problem.empty()) {
        std::cerr << problem << "\n";
        return kExitBadInput;
    }

    if (json) {
        std::ostringstream o;
        o << "{\"mesh\":" << core::jsonQuote(path) << ",\"cut\":" << (result.cut ? "true" : "false")
          << ",\"pieces\":[";
        for (std::size_t i = 0; i < result.pieces.size(); ++i) {
            const cutting::CutPiece& piece = result.pieces[i];
            o << (i ? "," : "") << "{\"file\":" << core::jsonQuote(pieceName(i)) << ",\"side\":\""
              << (piece.side == cutting::CutSide::Above ? "above" : "below") << "\""
              << ",\"triangles\":" << piece.mesh.triangleCount()
              << ",\"vertices\":" << piece.mesh.vertexCount()
              << ",\"closed\":" << (piece.closed ? "true" : "false")
              << ",\"volume\":" << core::formatNumber(piece.volume)
              << ",\"mass\":" << core::formatNumber(piece.mass) << ",\"center_of_mass\":["
              << core::formatNumber(piece.centerOfMass.x) << ","
              << core::formatNumber(piece.centerOfMass.y) << ","
              << core::formatNumber(piece.centerOfMass.z) << "]"
              << ",\"holds_fixed_point\":" << (piece.holdsFixedPoint ? "true" : "false")
              << ",\"cap_triangles\":" << piece.capTriangleCount
              << ",\"cap_area\":" << core::formatNumber(piece.capArea);
            if (piece.hasCap)
                o << ",\"cap_center\":[" << core::formatNumber(piece.capCenter.x) << ","
                  << core::formatNumber(piece.capCenter.y) << ","
                  << core::formatNumber(piece.capCenter.z) << "]";
            o << "}";
        }
        o << "],\"input_volume\":" << core::formatNumber(geometry::signedVolume(*mesh))
          << ",\"input_closed\":" << (result.inputClosed ? "true" : "false")
          << ",\"cap_loops\":" << result.capLoops << ",\"holes\":" << result.holes
          << ",\"open_chains\":" << result.openChains << ",\"notes\":[";
        for (std::size_t i = 0; i < result.notes.size(); ++i)
            o << (i ? "," : "") << core::jsonQuote(result.notes[i]);
        o << "],\"warnings\":[";
        for (std::size_t i = 0; i < result.warnings.size(); ++i)
            o << (i ? "," : "") << core::jsonQuote(result.warnings[i]);
        o << "],\"ms\":" << core::formatNumber(ms);
        if (benchText)
            o << ",\"first_ms\":" << core::formatNumber(timing.firstMs)
              << ",\"bench_cuts\":" << cuts;
        o << "}";
        std::cout << o.str() << "\n";
    } else if (benchText) {
        std::cout << path << ": " << cuts << " cut(s): ms " << core::formatNumber(ms)
                  << " (median after the first), first_ms " << core::formatNumber(timing.firstMs)
                  << "\n";
    }
    return kExitOk;
}

} // namespace

KAGE_COMMAND({"cut", "cut a mesh by a plane into capped pieces (OBJ)", kUsage, run});
