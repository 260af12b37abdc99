#pragma once

// Private to kage_render: what the renderer's passes (LitPass, SoundWavePass, ParticlePass,
// GlowPass, OverlayPass) share. Included only by the render library's .cpp files.

#include "runtime/core/Error.h"
#include "runtime/render/Gl.h"
#include "runtime/render/Material.h"
#include "runtime/render/Renderer.h"
#include "runtime/render/Shader.h"
#include "runtime/render/Texture.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <map>
#include <memory>
#include <string>

namespace kage::io {
class PackageFileSystem;
}

namespace kage::render {

/** The texture units programs sample: a material's named aliases, the lit pass's built-in
 * attenuation textures, the wavefront's textures, then a material's other aliases in order. */
enum TextureUnit {
    kUnitDiffuse = 0,
    kUnitNormal,
    kUnitSpecular,
    kUnitMap,
    kUnitBoxAttenuation,
    kUnitHalo,
    kUnitFalloff,
    kUnitWaveform,
    kUnitGrid,
    kUnitEntries,
    kUnitExtra
};

/** A mesh uploaded by Renderer::uploadMesh: positions, normals, tangents, UVs and (when the
 * mesh has them) colours in attributes 0..4, and its object-space bounds. */
struct GpuMesh {
    GLuint vao = 0;
    GLuint buffers[6] = {0, 0, 0, 0, 0, 0};
    GLsizei indexCount = 0;
    bool hasColours = false;
    glm::vec3 boundsMin{0}, boundsMax{0};
    GpuMesh() = default;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;
    ~GpuMesh() {
        glDeleteBuffers(6, buffers);
        glDeleteVertexArrays(1, &vao);
    }
};

/** The shader program of one material pass with one set of defines; `sound` when it was built
 * with the wavefront variant (and so reads the sound uniforms). */
struct MaterialProgram {
    std::unique_ptr<ShaderProgram> shader;
    bool sound = false;
};

/**
 * What every pass draws with: shader programs by material pass and defines (built once, a
 * failure kept as null), materials resolved with their problems reported once, the material
 * states and uniforms, the texture cache and the unit quad of screen passes (a triangle strip
 * over 0..1 in x and y, attribute 0). Its GL objects are deleted with it.
 */
class DrawContext {
public:
    DrawContext(const io::PackageFileSystem& files, MaterialLibrary& materials);
    ~DrawContext();
    DrawContext(const DrawContext&) = delete;
    DrawContext& operator=(const DrawContext&) = delete;

    /** Creates the unit quad; needs the current context. */
    void initialize();

    /** The program of `pass` with `extra` defines (light budget, constant textures) and, when
     * `soundVariant` is given, that define last (the wavefront variant). Null when it does not
     * build; its errors go to `diagnostics` the first time. */
    MaterialProgram* program(const MaterialPass& pass, core::Diagnostics& diagnostics,
                             const ShaderDefines& extra = {},
                             const ShaderDefines::value_type* soundVariant = nullptr);
    /** The material at `path`, null when it does not load or is abstract (problems reported once
     * per path). */
    const Material* resolveMaterial(const std::string& path, core::Diagnostics& diagnostics);
    /** Defines that let a lit pass skip texture fetches that cannot change the picture
     * (lit.frag). */
    ShaderDefines textureDefines(const Material& material, core::Diagnostics& diagnostics);
    /** Binds the material's textures and sets its uniforms on `program` (which is in use). */
    void bindMaterial(MaterialProgram& program, const Material& material, double time,
                      core::Diagnostics& diagnostics);
    /** Blending, depth test and write, and culling as the material asks. */
    void applyStates(const MaterialStates& states);

    TextureCache& textures() { return m_textures; }
    /** The unit quad's vertex array: bind it and draw a strip of 4 vertices. */
    GLuint screenQuad() const { return m_quadVao; }

private:
    const io::PackageFileSystem& m_files;
    MaterialLibrary& m_materials;
    TextureCache m_textures;
    std::map<std::string, std::unique_ptr<MaterialProgram>> m_programs;
    std::map<std::string, bool> m_reported;
    GLuint m_quadVao = 0, m_quadBuffer = 0;
};

/** One frame as every pass sees it. */
struct Frame {
    const Camera& camera;
    glm::mat4 viewProjection;
    double time;
    int width, height; // of the target, in pixels
    bool glow;         // drawing into the glow pass's offscreen target
    DrawContext& context;
    FrameStatistics& statistics; // passes add their draw calls and triangles
    core::Diagnostics& diagnostics;
};

} // namespace kage::render
