#pragma once

// Private to kage_render (see DrawContext.h).

#include "runtime/render/DrawContext.h"
#include "runtime/render/SoundWaves.h"

#include <glm/vec4.hpp>

#include <map>
#include <string>
#include <vector>

namespace kage::render {

/**
 * The sound wavefront on lit surfaces: the GPU side of SoundWaveSource and SoundWaveGrid. Each
 * frame, prepare() takes the sources active now (at most 128, in submission order), builds the
 * culling grid over the scene's bounds (culled mode), loads their waveforms into a 1D texture
 * array and uploads the grid; then bindTextures() before drawing, and the lit pass asks
 * setUniforms() of every program built with variant().
 */
class SoundWavePass {
public:
    explicit SoundWavePass(const io::PackageFileSystem& files) : m_files(files) {}
    ~SoundWavePass();
    SoundWavePass(const SoundWavePass&) = delete;
    SoundWavePass& operator=(const SoundWavePass&) = delete;

    /** Creates the grid and entries textures (1 x 1, zero); needs the current context. */
    void initialize();

    void setMode(SoundWaveMode mode) { m_mode = mode; }
    void setDefaultWaveform(const std::string& packagePath) { m_waveformPath = packagePath; }
    void setCellSize(float metres) { m_cellSize = metres; }
    void setColour(glm::vec3 colour) { m_colour = colour; }

    /** The sources of `sources` active at `time`, their grid within [sceneMin, sceneMax] and
     * textures; counts them into `statistics`. Waveforms that do not load are reported. */
    void prepare(const std::vector<SoundWaveSource>& sources, double time, glm::vec3 sceneMin,
                 glm::vec3 sceneMax, FrameStatistics& statistics, core::Diagnostics& diagnostics);
    /** Whether a source is active this frame (lit programs then use the variant). */
    bool active() const { return !m_active.empty(); }
    /** Binds the waveform, grid and entries textures to their units (when active). */
    void bindTextures() const;
    /** The define that builds the wavefront into a lit program: culled or the reference loop. */
    ShaderDefines::value_type variant() const;
    /** Sets this frame's sound uniforms on `shader` (in use). */
    void setUniforms(ShaderProgram& shader) const;

    const SoundWaveGrid& grid() const { return m_grid; }

private:
    void updateWaveforms(const std::vector<SoundWaveSource>& active,
                         core::Diagnostics& diagnostics);
    void upload();

    const io::PackageFileSystem& m_files;
    SoundWaveMode m_mode = SoundWaveMode::Culled;
    float m_cellSize = 0.5f;
    std::string m_waveformPath = "Base/textures/waveform.png";
    glm::vec3 m_colour{0.45f, 0.75f, 1.0f};

    SoundWaveGrid m_grid;
    std::vector<SoundWaveSource> m_active;
    std::vector<glm::vec4> m_source, m_shape; // per active source: the uniform arrays
    GLuint m_waveformTexture = 0;             // GL_TEXTURE_1D_ARRAY: one waveform per layer
    std::string m_waveformKey;                // the paths it holds, in layer order
    std::map<std::string, int> m_waveformLayers;
    GLuint m_gridTexture = 0, m_entriesTexture = 0;
    std::vector<glm::vec4> m_uploadGrid, m_uploadEntries; // reused each frame
    glm::ivec2 m_gridTextureSize{1, 1};
    int m_entryRows = 0; // the entries texture starts 1 x 1: the first upload allocates
};

} // namespace kage::render
