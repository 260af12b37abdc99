// `kage mesh` and `kage lod`: what a level designer checks before placing an asset, and one
// LOD level written as OBJ. All the work is in kage_geometry; this file parses and prints.

#include "runtime/app/Command.h"
#include "runtime/core/Error.h"
#include "runtime/core/Text.h"
#include "runtime/geometry/Lod.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/MeshReport.h"
#include "runtime/geometry/ObjFormat.h"

#include <cmath>
#include <iostream>

using namespace kage;
using namespace kage::app;

namespace {

/** --report json, or none; anything else is a usage error. */
bool wantsJson(Arguments& args) {
    std::optional<std::string> report = args.value("--report");
    if (!report) return false;
    if (*report != "json") throw UsageError{"--report takes `json`, not `" + *report + "`"};
    return true;
}

std::string onlyPositional(Arguments& args, const char* what) {
    std::vector<std::string> rest = args.positionals();
    if (rest.empty()) throw UsageError{std::string("missing ") + what};
    if (rest.size() > 1) throw UsageError{"unexpected argument `" + rest[1] + "`"};
    return rest[0];
}

/**
 * The mesh, with every diagnostic printed (warnings too, but only errors fail the command). With
 * `locateNonManifold`, a non-manifold edge is also reported, as a warning at its first face.
 */
std::optional<geometry::Mesh> load(const std::string& path, bool locateNonManifold = false) {
    core::Diagnostics diagnostics;
    geometry::ImportedModel model;
    std::optional<geometry::Mesh> mesh = geometry::importMesh(path, diagnostics, {}, &model);
    if (mesh && locateNonManifold)
        geometry::reportNonManifoldEdge(model, *mesh, diagnostics, /*asError=*/false);
    if (!diagnostics.empty()) std::cerr << diagnostics.toString();
    return mesh;
}

int runMesh(Arguments& args) {
    bool json = wantsJson(args);
    std::string path = onlyPositional(args, "MESH");
    std::optional<geometry::Mesh> mesh = load(path, /*locateNonManifold=*/true);
    if (!mesh) return kExitBadInput;
    geometry::MeshReport report = geometry::reportMesh(*mesh);
    if (json)
        std::cout << report.toJson(path) << "\n";
    else
        std::cout << path << "\n" << report.toText();
    return kExitOk;
}

int runLod(Arguments& args) {
    bool json = wantsJson(args);
    std::optional<std::string> ratioText = args.value("--ratio");
    std::optional<std::string> trianglesText = args.value("--triangles");
    std::optional<std::string> out = args.value("--out");
    bool looseSeams = args.flag("--no-keep-seams");
    std::string path = onlyPositional(args, "MESH");
    if (!out) throw UsageError{"missing --out OUT.obj"};
    if (ratioText.has_value() == trianglesText.has_value())
        throw UsageError{"give exactly one of --ratio R and --triangles N"};
    geometry::LodOptions options;
    options.keepSeams = !looseSeams;
    if (ratioText) {
        std::optional<double> r = core::parseDouble(*ratioText);
        if (!r || !(*r > 0.0) || !(*r <= 1.0))
            throw UsageError{"--ratio must be a number in (0, 1], not `" + *ratioText + "`"};
        options.ratio = static_cast<float>(*r);
    } else {
        std::optional<long long> n = core::parseInteger(*trianglesText);
        if (!n || *n < 1)
            throw UsageError{"--triangles must be a whole number of at least 1, not `" +
                             *trianglesText + "`"};
        options.targetTriangles = static_cast<std::size_t>(*n);
    }

    std::optional<geometry::Mesh> mesh = load(path);
    if (!mesh) return kExitBadInput;
    geometry::LodLevel level = geometry::generateLod(*mesh, options);
    core::Diagnostics diagnostics;
    geometry::ObjWriteOptions write;
    write.header = "Kage LOD of " + path;
    if (!geometry::saveObj(level.mesh, *out, diagnostics, write)) {
        std::cerr << diagnostics.toString();
        return kExitBadInput;
    }
    const geometry::Topology& t = level.mesh.topology();
    if (json) {
        std::cout << "{\"file\":" << core::jsonQuote(path) << ",\"out\":" << core::jsonQuote(*out)
                  << ",\"inputTriangles\":" << mesh->triangleCount()
                  << ",\"targetTriangles\":" << level.targetTriangles
                  << ",\"triangles\":" << level.mesh.triangleCount()
                  << ",\"vertices\":" << level.mesh.vertexCount()
                  << ",\"closed\":" << (t.isClosed() ? "true" : "false")
                  << ",\"manifold\":" << (t.isManifold() ? "true" : "false")
                  << ",\"error\":" << core::formatFloat(level.geometricError)
                  << ",\"relativeError\":" << core::formatFloat(level.relativeError) << "}\n";
    } else {
        std::cout << *out << "\n"
                  << "triangles: " << level.mesh.triangleCount() << " (target "
                  << level.targetTriangles << ", input " << mesh->triangleCount() << ")\n"
                  << "error: " << core::formatFloat(level.geometricError) << " ("
                  << core::formatFloat(level.relativeError * 100.0f)
                  << "% of the bounding radius)\n"
                  << "closed: " << (t.isClosed() ? "yes" : "no") << "\n";
    }
    return kExitOk;
}

} // namespace

KAGE_COMMAND(
    {"mesh", "check a mesh file: counts, bounds, closed, manifold, volume",
     "usage: kage mesh MESH [--report json]\n"
     "\n"
     "Reads MESH (.obj, .ply, .off, .gltf, .glb) and prints what to check before placing it:\n"
     "triangles, vertices, submeshes with their materials, bounds, whether it is closed and\n"
     "manifold (positions welded, so UV seams do not count as holes), boundary edges, volume\n"
     "(closed meshes) and where the first problems are. A non-manifold edge is also reported\n"
     "as a warning at the first face on it (file:line:col, or the glTF JSON path). A file that\n"
     "is not what it says (binary or UTF-16 text, coordinates that are not finite, no\n"
     "triangles) is refused with a located error.\n"
     "\n"
     "  --report json   print one JSON object on stdout instead of text\n"
     "\n"
     "Exit codes: 0 ok, 1 bad input (file:line:col: error: ... on stderr), 2 bad usage.\n",
     runMesh});

KAGE_COMMAND(
    {"lod", "write one level of detail of a mesh as OBJ, with its error",
     "usage: kage lod MESH (--ratio R | --triangles N) --out OUT.obj [--no-keep-seams] [--report "
     "json]\n"
     "\n"
     "Decimates MESH with quadric error (OpenMesh), keeping UV seams and open boundaries and the\n"
     "topology (a closed mesh stays closed), and writes OUT.obj. Prints the triangles reached\n"
     "and the geometric error (a Hausdorff distance estimate, in mesh units) so a switch\n"
     "distance can be chosen.\n"
     "\n"
     "  --ratio R        keep this fraction of the triangles, 0 < R <= 1\n"
     "  --triangles N    or aim for N triangles\n"
     "  --out OUT.obj    where to write the level\n"
     "  --no-keep-seams  let collapses cross UV/normal seams (fewer triangles, smeared UVs)\n"
     "  --report json    print one JSON object on stdout instead of text\n"
     "\n"
     "Exit codes: 0 ok, 1 bad input (file:line:col: error: ... on stderr), 2 bad usage.\n",
     runLod});
