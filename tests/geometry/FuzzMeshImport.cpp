// Fuzz target: any bytes through the mesh importers (format guessed from the content), then
// topology, report and an OBJ round trip on whatever loads. Must never crash, hang or leak.

#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/MeshReport.h"
#include "runtime/geometry/ObjFormat.h"

#include <cstdint>
#include <cstdlib>
#include <string>

using namespace kage;
using namespace kage::geometry;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 20)) return 0;
    std::string bytes(reinterpret_cast<const char*>(data), size);
    MeshFormat format = MeshFormat::Obj;
    if (bytes.rfind("glTF", 0) == 0)
        format = MeshFormat::Glb;
    else if (bytes.rfind("{", 0) == 0)
        format = MeshFormat::Gltf;
    else if (bytes.rfind("ply", 0) == 0)
        format = MeshFormat::Ply;
    else if (bytes.find("OFF") < 8)
        format = MeshFormat::Off;
    core::Diagnostics d;
    std::optional<ImportedModel> model = importModelFromBytes(bytes, format, "fuzz", d);
    if (!model) {
        if (!d.hasErrors()) std::abort(); // a refusal must say why
        return 0;
    }
    Mesh mesh = model->flatten();
    if (!mesh.validate().empty()) std::abort();
    MeshReport report = reportMesh(mesh);
    (void)report.toJson();
    core::Diagnostics again;
    std::optional<Mesh> back = readObj(writeObj(mesh), "roundtrip", again);
    if (!back || back->triangleCount() != mesh.triangleCount()) std::abort();
    return 0;
}
