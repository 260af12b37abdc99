#pragma once

#include "runtime/core/Error.h"

#include <glm/vec2.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kage::io {
class PackageFileSystem;
struct XmlDocument;
struct XmlElement;
} // namespace kage::io

namespace kage::render {

enum class Blending { None, Alpha, Additive, Multiply };
enum class DepthTest { Less, LessEqual, Equal, Always };
enum class Culling { Back, Front, None };
/** Draw order bucket: background (sky) first, then opaque, alpha-tested, transparent (back to
 * front), overlay (HUD). */
enum class SortType { Background, Opaque, AlphaTest, Transparent, Overlay };

/** The render states of a material once its inheritance is resolved. */
struct MaterialStates {
    Blending blending = Blending::None;
    DepthTest depthTest = DepthTest::Less;
    bool depthWrite = true;
    Culling culling = Culling::Back;
    SortType sort = SortType::Opaque;
    float alphaCutoff = 0.5f;
};

/** A texture bound under an alias; the shader samples it as `<alias>Map` (diffuseMap, normalMap,
 * ...). */
struct MaterialTexture {
    std::string alias;
    std::string file;       // package path
    int frames = 1;         // animated textures (flip-books): frames stacked top to bottom, one per
                            // 1/frames of the height
    float fps = 10;         // flip-book frames per second
    bool loop = true;       // false: the flip-book holds its last frame
    glm::vec2 scroll{0, 0}; // UV units per second
};

/** One pass: a vertex and a fragment shader (package paths) compiled with its defines. */
struct MaterialPass {
    std::string name;
    std::string vertex;
    std::string fragment;
    std::vector<std::pair<std::string, std::string>> defines;
    bool lighting = true; // whether the scene's lights (and sound waves) are fed to it
};

/**
 * A material with its inheritance resolved: the thesis's listings 13–16 in XML. Everything a
 * parent defines is inherited; a child overrides texture aliases and parameters by name,
 * state attributes one by one, and passes by name (a new name adds a pass).
 */
struct Material {
    std::string path;                 // package path of the file
    std::vector<std::string> lineage; // this file, its parent, the parent's parent, ...
    bool isAbstract = false;
    MaterialStates states;
    std::map<std::string, MaterialTexture> textures; // by alias
    std::map<std::string, std::string> parameters;   // by name, text form ("32", "1 0.5 0")
    std::vector<MaterialPass> passes;

    const MaterialTexture* texture(const std::string& alias) const;
    /** A float parameter, or `fallback` when absent or not a number. */
    float number(const std::string& name, float fallback) const;
};

/**
 * Loads `.kmaterial` files by package path and resolves their inheritance, caching each file.
 * Order: the file is read and checked against schemas/material.xsd; its parent is resolved
 * (recursively, a cycle is an error at the `parent` attribute); then the child's states
 * (`parent="File#Block"` first, then its own attributes), textures, parameters and passes are
 * laid over the parent's. A named `stateBlock` is the thesis's externally defined element
 * (listing 16): define it once, reference it from any material as `File.kmaterial#Name`, or
 * `#Name` within the same file. Every error carries file:line:col.
 * \code
 * MaterialLibrary materials(files);
 * core::Diagnostics d;
 * if (const Material* m = materials.load("Base/materials/Stone.kmaterial", d))
 * use(m->states.culling); \endcode
 */
class MaterialLibrary {
public:
    explicit MaterialLibrary(const io::PackageFileSystem& files);
    ~MaterialLibrary();

    /** The resolved material, or null (with located errors in `diagnostics`). Cached, errors
     * included. */
    const Material* load(const std::string& packagePath, core::Diagnostics& diagnostics);
    /** Forgets every cached file (for reloading while playing). */
    void clear();
    /** The parsed file (for locating its elements), or null when it was never loaded or did not
     * parse. */
    const io::XmlDocument* document(const std::string& packagePath) const;

private:
    struct File;
    const File* file(const std::string& packagePath, core::Diagnostics& diagnostics,
                     const core::SourceLocation& referencedFrom);
    const Material* resolve(const std::string& packagePath, core::Diagnostics& diagnostics,
                            std::vector<std::string>& chain,
                            const core::SourceLocation& referencedFrom);
    bool applyStates(const File& file, const io::XmlElement& states, MaterialStates& out,
                     core::Diagnostics& diagnostics, std::vector<std::string>& chain);

    const io::PackageFileSystem& m_files;
    std::map<std::string, std::unique_ptr<File>> m_parsed;
    std::map<std::string, std::unique_ptr<Material>> m_resolved;
    std::map<std::string, core::Diagnostics> m_failed;
};

/**
 * The semantic checks of `kage validate` for one material file, beyond its schema: it
 * resolves (parent found, no cycle, state blocks known, passes complete), every texture file
 * it names exists (a cube map's six faces), every texture alias is sampled by one of its
 * passes' shaders (`u<Alias>`), and those shaders exist. Findings are located in the file
 * (file:line:col, the file named by its package path).
 */
void checkMaterial(const io::PackageFileSystem& files, const std::string& packagePath,
                   core::Diagnostics& diagnostics);

} // namespace kage::render
