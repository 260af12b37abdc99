#include "runtime/render/SoundWavePass.h"

#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Image.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace kage::render {

namespace {

constexpr int kMaxSoundSources = 128; // soundwaves.glsl
constexpr int kEntriesWidth = 4096;   // texels per row of the wavefront entries texture

} // namespace

SoundWavePass::~SoundWavePass() {
    if (m_gridTexture) {
        glDeleteTextures(1, &m_gridTexture);
        glDeleteTextures(1, &m_entriesTexture);
    }
    if (m_waveformTexture) glDeleteTextures(1, &m_waveformTexture);
}

void SoundWavePass::initialize() {
    glGenTextures(1, &m_gridTexture);
    glGenTextures(1, &m_entriesTexture);
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    for (GLuint t : {m_gridTexture, m_entriesTexture}) {
        // Read with textureLod at texel centres: nearest, and zero (an empty list) outside the
        // grid.
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float border[4] = {0, 0, 0, 0};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, border);
    }
}

void SoundWavePass::prepare(const std::vector<SoundWaveSource>& sources, double time,
                            glm::vec3 sceneMin, glm::vec3 sceneMax, FrameStatistics& statistics,
                            core::Diagnostics& diagnostics) {
    m_active.clear();
    for (const SoundWaveSource& s : sources)
        if (s.active(time) && int(m_active.size()) < kMaxSoundSources) m_active.push_back(s);
    statistics.soundSources = int(m_active.size());
    const bool sound = !m_active.empty();
    if (sound && m_mode == SoundWaveMode::Culled) {
        m_grid.build(m_active, time, sceneMin, sceneMax, m_cellSize);
        statistics.soundGridEntries = int(m_grid.entries.size());
    }
    if (sound) updateWaveforms(m_active, diagnostics);
    m_source.clear();
    m_shape.clear();
    for (const SoundWaveSource& s : m_active) {
        m_source.emplace_back(s.position, s.front(time));
        float width = std::max(1e-4f, s.speed * s.duration);
        auto layer = m_waveformLayers.find(s.waveform.empty() ? m_waveformPath : s.waveform);
        float row = layer == m_waveformLayers.end() ? 0.0f : float(layer->second);
        m_shape.emplace_back(1.0f / width, 1.0f / std::max(1e-4f, s.range), row, s.intensity);
    }
    if (sound && m_mode == SoundWaveMode::Culled) upload();
}

void SoundWavePass::bindTextures() const {
    if (!active()) return;
    glActiveTexture(GL_TEXTURE0 + kUnitWaveform);
    glBindTexture(GL_TEXTURE_1D_ARRAY, m_waveformTexture);
    glActiveTexture(GL_TEXTURE0 + kUnitGrid);
    glBindTexture(GL_TEXTURE_2D, m_gridTexture);
    glActiveTexture(GL_TEXTURE0 + kUnitEntries);
    glBindTexture(GL_TEXTURE_2D, m_entriesTexture);
}

ShaderDefines::value_type SoundWavePass::variant() const {
    return {m_mode == SoundWaveMode::Reference ? "KAGE_SOUND_WAVES_REFERENCE" : "KAGE_SOUND_WAVES",
            "1"};
}

void SoundWavePass::setUniforms(ShaderProgram& s) const {
    glUniform1i(s.uniform("uSoundCount"), GLint(m_source.size()));
    glUniform4fv(s.uniform("uSoundSource[0]"), GLsizei(m_source.size()),
                 glm::value_ptr(m_source[0]));
    glUniform4fv(s.uniform("uSoundShape[0]"), GLsizei(m_shape.size()), glm::value_ptr(m_shape[0]));
    glUniform3fv(s.uniform("uSoundColour"), 1, glm::value_ptr(m_colour));
    glUniform1i(s.uniform("uSoundWaveforms"), kUnitWaveform);
    glUniform1i(s.uniform("uSoundGrid"), kUnitGrid);
    glUniform1i(s.uniform("uSoundEntries"), kUnitEntries);
    glUniform4f(s.uniform("uSoundGridTransform"), m_grid.origin.x, m_grid.origin.z,
                1.0f / (m_grid.cellSize * float(std::max(1, m_grid.width))),
                1.0f / (m_grid.cellSize * float(std::max(1, m_grid.height))));
    glUniform1f(s.uniform("uSoundEntryStep"), 1.0f / float(kEntriesWidth));
}

void SoundWavePass::upload() {
    // soundwaves.glsl reads only floats at texel centres (llvmpipe pays more for integer
    // textures and integer address maths than for the fetch itself): per cell (u, v, count)
    // of its first entry, and per entry two neighbouring texels, the source's position/front
    // and its shape. A cell's list never crosses a row, so the shader steps along u only.
    const int cellCount = m_grid.width * m_grid.height;
    std::vector<glm::vec4>& grid = m_uploadGrid;
    std::vector<glm::vec4>& entries = m_uploadEntries;
    grid.assign(std::size_t(std::max(1, cellCount)), glm::vec4(0));
    int rows = 1, column = 0;
    for (int c = 0; c < cellCount; ++c) { // place each list, never across a row
        int count = int(m_grid.cells[std::size_t(c)] & 255u);
        if (count == 0) continue;
        if (column + 2 * count > kEntriesWidth) {
            ++rows;
            column = 0;
        }
        grid[std::size_t(c)] = glm::vec4(float(column), float(rows - 1), float(count), 0);
        column += 2 * count;
    }
    entries.resize(std::size_t(rows) * kEntriesWidth);
    for (int c = 0; c < cellCount; ++c) {
        glm::vec4& g = grid[std::size_t(c)];
        if (g.z == 0) continue;
        std::size_t at = std::size_t(g.y) * kEntriesWidth + std::size_t(g.x);
        std::uint32_t first = m_grid.cells[std::size_t(c)] >> 8;
        for (std::uint32_t e = 0; e < std::uint32_t(g.z); ++e) {
            std::uint32_t index = m_grid.entries[first + e];
            entries[at + 2 * e] = m_source[index];
            entries[at + 2 * e + 1] = m_shape[index];
        }
        g.x = (g.x + 0.5f) / float(kEntriesWidth);
        g.y = (g.y + 0.5f) / float(rows);
    }
    // Storage is reallocated only when it must grow (entries) or change size (the grid, whose
    // zero border is what the shader reads outside it); otherwise the texels are replaced.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    glBindTexture(GL_TEXTURE_2D, m_gridTexture);
    glm::ivec2 gridSize(std::max(1, m_grid.width), std::max(1, m_grid.height));
    if (gridSize != m_gridTextureSize) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, gridSize.x, gridSize.y, 0, GL_RGBA, GL_FLOAT,
                     grid.data());
        m_gridTextureSize = gridSize;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, gridSize.x, gridSize.y, GL_RGBA, GL_FLOAT,
                        grid.data());
    }
    glBindTexture(GL_TEXTURE_2D, m_entriesTexture);
    if (rows != m_entryRows) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kEntriesWidth, rows, 0, GL_RGBA, GL_FLOAT,
                     entries.data());
        m_entryRows = rows;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kEntriesWidth, rows, GL_RGBA, GL_FLOAT,
                        entries.data());
    }
}

void SoundWavePass::updateWaveforms(const std::vector<SoundWaveSource>& active,
                                    core::Diagnostics& diagnostics) {
    // One layer per distinct waveform of the active sources (the default first), all resampled
    // to the widest; rebuilt only when that set changes.
    std::vector<std::string> paths{m_waveformPath};
    for (const SoundWaveSource& s : active)
        if (!s.waveform.empty() && std::find(paths.begin(), paths.end(), s.waveform) == paths.end())
            paths.push_back(s.waveform);
    std::string key;
    for (const std::string& p : paths)
        key += p + "\n";
    if (key == m_waveformKey && m_waveformTexture) return;
    m_waveformKey = key;
    m_waveformLayers.clear();
    std::vector<std::vector<float>> rows;
    std::size_t width = 1;
    for (const std::string& path : paths) {
        std::vector<float> row;
        std::string error;
        if (auto file = m_files.tryResolve(path, &error)) {
            if (auto image = loadImage(*file, diagnostics, path))
                for (int x = 0; x < image->width; ++x)
                    row.push_back(float(image->at(x, 0)[0]) / 255.0f);
        } else {
            diagnostics.error({path}, "unknown waveform `" + path + "`: " + error);
        }
        if (row.empty()) continue; // its sources use the default (layer 0)
        m_waveformLayers[path] = int(rows.size());
        width = std::max(width, row.size());
        rows.push_back(std::move(row));
    }
    if (rows.empty()) rows.push_back({0.0f});
    std::vector<float> texels;
    for (const std::vector<float>& row : rows)
        for (std::size_t x = 0; x < width; ++x) {
            // Linear resampling onto the common width, texel centres to texel centres.
            float at = width == 1 ? 0.0f : float(x) * float(row.size() - 1) / float(width - 1);
            std::size_t i = std::min(row.size() - 1, std::size_t(at));
            std::size_t j = std::min(row.size() - 1, i + 1);
            texels.push_back(row[i] + (row[j] - row[i]) * (at - float(i)));
        }
    if (!m_waveformTexture) glGenTextures(1, &m_waveformTexture);
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
    glBindTexture(GL_TEXTURE_1D_ARRAY, m_waveformTexture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_1D_ARRAY, 0, GL_R32F, GLsizei(width), GLsizei(rows.size()), 0, GL_RED,
                 GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

} // namespace kage::render
