#include "runtime/render/Texture.h"

#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Gl.h"

#include <algorithm>

namespace kage::render {

namespace {
// Textures are created on a unit no draw binds to, so loading one mid-frame never replaces
// a texture already bound for drawing.
void useScratchUnit() {
    glActiveTexture(GL_TEXTURE0 + Texture::kScratchUnit);
}
} // namespace

Texture::~Texture() {
    if (m_id) glDeleteTextures(1, &m_id);
}

unsigned Texture::target() const {
    switch (m_kind) {
    case Kind::Texture1D:
        return GL_TEXTURE_1D;
    case Kind::Cube:
        return GL_TEXTURE_CUBE_MAP;
    default:
        return GL_TEXTURE_2D;
    }
}

void Texture::bind(int unit) const {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(target(), m_id);
}

std::unique_ptr<Texture> Texture::fromImage(const Image& image, bool mipmaps, bool repeat) {
    std::unique_ptr<Texture> t(new Texture());
    t->m_width = image.width;
    t->m_height = image.height;
    if (image.pixels.size() >= 4) {
        const std::uint8_t* first = image.pixels.data();
        t->m_constant = true;
        for (std::size_t i = 4; i < image.pixels.size() && t->m_constant; i += 4)
            t->m_constant = std::equal(first, first + 4, image.pixels.data() + i);
        t->m_constantColour = glm::vec4(first[0], first[1], first[2], first[3]) / 255.0f;
    }
    glGenTextures(1, &t->m_id);
    useScratchUnit();
    glBindTexture(GL_TEXTURE_2D, t->m_id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Image rows run top to bottom; GL's t runs bottom to top, so UV (0,0) is the image's bottom
    // left.
    std::vector<std::uint8_t> flipped(image.pixels.size());
    std::size_t row = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.pixels.data() + std::size_t(image.height - 1 - y) * row, row,
                    flipped.data() + std::size_t(y) * row);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, flipped.data());
    GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    if (mipmaps) {
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    } else {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
    return t;
}

std::unique_ptr<Texture> Texture::oneDimensional(const Image& image) {
    std::unique_ptr<Texture> t(new Texture());
    t->m_kind = Kind::Texture1D;
    t->m_width = image.width;
    t->m_height = 1;
    glGenTextures(1, &t->m_id);
    useScratchUnit();
    glBindTexture(GL_TEXTURE_1D, t->m_id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, image.width, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.pixels.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    return t;
}

std::unique_ptr<Texture> Texture::cube(const std::array<Image, 6>& faces) {
    std::unique_ptr<Texture> t(new Texture());
    t->m_kind = Kind::Cube;
    t->m_width = faces[0].width;
    t->m_height = faces[0].height;
    glGenTextures(1, &t->m_id);
    useScratchUnit();
    glBindTexture(GL_TEXTURE_CUBE_MAP, t->m_id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < 6; ++i)
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), 0, GL_RGBA8,
                     faces[std::size_t(i)].width, faces[std::size_t(i)].height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, faces[std::size_t(i)].pixels.data());
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    return t;
}

std::unique_ptr<Texture> Texture::solid(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                                        std::uint8_t a) {
    Image image;
    image.width = image.height = 1;
    image.pixels = {r, g, b, a};
    return fromImage(image, false, true);
}

Texture* TextureCache::get(const std::string& packagePath, core::Diagnostics& diagnostics,
                           Texture::Kind kind) {
    std::string key = packagePath + (kind == Texture::Kind::Texture1D ? "#1d"
                                     : kind == Texture::Kind::Cube    ? "#cube"
                                                                      : "");
    if (auto it = m_textures.find(key); it != m_textures.end()) return it->second.get();
    std::unique_ptr<Texture> texture;
    auto loadOne = [&](const std::string& path) -> std::optional<Image> {
        std::string error;
        auto file = m_files.tryResolve(path, &error);
        if (!file) {
            diagnostics.error({path}, "unknown texture `" + path + "`: " + error);
            return std::nullopt;
        }
        return loadImage(*file, diagnostics, path);
    };
    if (kind == Texture::Kind::Cube) {
        const std::string suffix = "_px.png";
        if (packagePath.size() <= suffix.size() ||
            packagePath.substr(packagePath.size() - suffix.size()) != suffix) {
            diagnostics.error({packagePath},
                              "a cube map is named by its +X face, a file ending in `_px.png`");
        } else {
            std::string stem = packagePath.substr(0, packagePath.size() - suffix.size());
            std::array<Image, 6> faces;
            bool ok = true;
            const char* names[6] = {"_px", "_nx", "_py", "_ny", "_pz", "_nz"};
            for (int i = 0; i < 6 && ok; ++i) {
                auto image = loadOne(stem + names[i] + ".png");
                if (!image)
                    ok = false;
                else
                    faces[std::size_t(i)] = std::move(*image);
                if (ok && (faces[std::size_t(i)].width != faces[0].width ||
                           faces[std::size_t(i)].height != faces[0].height ||
                           faces[std::size_t(i)].width != faces[std::size_t(i)].height)) {
                    diagnostics.error({stem + names[i] + ".png"},
                                      "cube map faces must be square and all the same size");
                    ok = false;
                }
            }
            if (ok) texture = Texture::cube(faces);
        }
    } else if (auto image = loadOne(packagePath)) {
        texture = kind == Texture::Kind::Texture1D ? Texture::oneDimensional(*image)
                                                   : Texture::fromImage(*image);
    }
    return m_textures.emplace(key, std::move(texture)).first->second.get();
}

} // namespace kage::render
