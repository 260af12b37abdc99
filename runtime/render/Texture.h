#pragma once

#include "runtime/render/Image.h"

#include <glm/vec4.hpp>

#include <array>
#include <map>
#include <memory>
#include <string>

namespace kage::io {
class PackageFileSystem;
}

namespace kage::render {

/**
 * An OpenGL texture (2D, 1D or cube map) owned by this object. 2D textures get a full mip
 * chain and trilinear filtering; 1D textures (waveforms, gradients) are clamped and linear.
 */
class Texture {
public:
    enum class Kind { Texture2D, Texture1D, Cube };
    /** The texture unit used while creating textures; drawing never binds to it. */
    static constexpr int kScratchUnit = 31;

    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    static std::unique_ptr<Texture> fromImage(const Image& image, bool mipmaps = true,
                                              bool repeat = true);
    /** The image's first row as a 1D texture. */
    static std::unique_ptr<Texture> oneDimensional(const Image& image);
    /** Faces in GL order: +X, -X, +Y, -Y, +Z, -Z; all square and the same size. */
    static std::unique_ptr<Texture> cube(const std::array<Image, 6>& faces);
    /** A 1x1 texture of one colour (the defaults for missing aliases). */
    static std::unique_ptr<Texture> solid(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                                          std::uint8_t a);

    unsigned id() const { return m_id; }
    unsigned target() const;
    Kind kind() const { return m_kind; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    /** Whether every texel has the same colour (a solid default, a flat normal): sampling it is a
     * constant. */
    bool constant() const { return m_constant; }
    /** That colour in 0..1 (meaningful when constant()). */
    glm::vec4 constantColour() const { return m_constantColour; }
    void bind(int unit) const;

private:
    Texture() = default;
    unsigned m_id = 0;
    Kind m_kind = Kind::Texture2D;
    int m_width = 0;
    int m_height = 0;
    bool m_constant = false;
    glm::vec4 m_constantColour{0, 0, 0, 0};
};

/**
 * Textures by package path, each loaded once. A cube map is named by its +X face file ending
 * in `_px.png` (siblings `_nx _py _ny _pz _nz`). Failures are reported once and give null.
 */
class TextureCache {
public:
    explicit TextureCache(const io::PackageFileSystem& files) : m_files(files) {}
    Texture* get(const std::string& packagePath, core::Diagnostics& diagnostics,
                 Texture::Kind kind = Texture::Kind::Texture2D);
    void clear() { m_textures.clear(); }

private:
    const io::PackageFileSystem& m_files;
    std::map<std::string, std::unique_ptr<Texture>> m_textures; // null: failed
};

} // namespace kage::render
