#include "runtime/render/Material.h"

#include "runtime/core/Text.h"
#include "runtime/io/File.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/io/Xml.h"
#include "runtime/render/Shader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

namespace kage::render {

const MaterialTexture* Material::texture(const std::string& alias) const {
    auto it = textures.find(alias);
    return it == textures.end() ? nullptr : &it->second;
}

float Material::number(const std::string& name, float fallback) const {
    auto it = parameters.find(name);
    if (it == parameters.end()) return fallback;
    char* end = nullptr;
    float value = std::strtof(it->second.c_str(), &end);
    return end == it->second.c_str() ? fallback : value;
}

struct MaterialLibrary::File {
    io::XmlDocument document;
};

MaterialLibrary::MaterialLibrary(const io::PackageFileSystem& files) : m_files(files) {}
MaterialLibrary::~MaterialLibrary() = default;

void MaterialLibrary::clear() {
    m_parsed.clear();
    m_resolved.clear();
    m_failed.clear();
}

const MaterialLibrary::File* MaterialLibrary::file(const std::string& packagePath,
                                                   core::Diagnostics& diagnostics,
                                                   const core::SourceLocation& referencedFrom) {
    auto it = m_parsed.find(packagePath);
    if (it != m_parsed.end()) return it->second.get();
    core::SourceLocation where =
        referencedFrom.file.empty() ? core::SourceLocation{packagePath} : referencedFrom;
    if (packagePath.size() < 10 || packagePath.substr(packagePath.size() - 10) != ".kmaterial") {
        diagnostics.error(where, "`" + packagePath + "` is not a material file (.kmaterial)");
        return nullptr;
    }
    std::string error;
    auto resolved = m_files.tryResolve(packagePath, &error);
    if (!resolved) {
        diagnostics.error(where, "unknown material `" + packagePath + "`: " + error);
        return nullptr;
    }
    auto text = io::readTextFile(*resolved, 4u * 1024u * 1024u, &error);
    if (!text) {
        diagnostics.error(where, "cannot read material `" + packagePath + "`: " + error);
        return nullptr;
    }
    auto document = io::loadKageText(*text, packagePath, "material", diagnostics);
    if (!document) return nullptr;
    auto parsed = std::make_unique<File>();
    parsed->document = std::move(*document);
    return m_parsed.emplace(packagePath, std::move(parsed)).first->second.get();
}

namespace {

template <class E>
bool parseEnum(const std::string& text, std::initializer_list<std::pair<const char*, E>> names,
               E& out) {
    for (const auto& [name, value] : names)
        if (text == name) {
            out = value;
            return true;
        }
    return false;
}

} // namespace

bool MaterialLibrary::applyStates(const File& file, const io::XmlElement& states,
                                  MaterialStates& out, core::Diagnostics& diagnostics,
                                  std::vector<std::string>& chain) {
    bool ok = true;
    if (auto parent = states.attribute("parent")) {
        std::string reference = parent->value;
        auto hash = reference.find('#');
        std::string target = hash == std::string::npos ? reference : reference.substr(0, hash);
        std::string block = hash == std::string::npos ? std::string() : reference.substr(hash + 1);
        core::SourceLocation where = file.document.locate(*parent);
        if (block.empty()) {
            diagnostics.error(
                where, "a states parent names a state block: `File.kmaterial#Name` or `#Name`");
            return false;
        }
        const File* source = target.empty() ? &file : this->file(target, diagnostics, where);
        if (!source) return false;
        std::string key = (target.empty() ? file.document.path : target) + "#" + block;
        if (std::find(chain.begin(), chain.end(), key) != chain.end()) {
            diagnostics.error(where, "state block `" + key + "` inherits from itself");
            return false;
        }
        const io::XmlElement* found = nullptr;
        std::vector<std::string> known;
        for (const io::XmlElement* candidate : source->document.root.childrenNamed("stateBlock")) {
            known.push_back(candidate->get("name", ""));
            if (candidate->get("name", "") == block) found = candidate;
        }
        if (!found) {
            std::string message =
                "unknown state block `" + block + "` in `" + source->document.path + "`";
            if (!known.empty()) {
                std::string list;
                for (const auto& k : known)
                    list += (list.empty() ? "" : ", ") + k;
                message += " (it defines: " + list + ")";
            }
            diagnostics.error(where, message);
            return false;
        }
        chain.push_back(key);
        ok = applyStates(*source, *found, out, diagnostics, chain) && ok;
        chain.pop_back();
    }
    // The schema has checked the values; these parse what it allows.
    if (auto v = states.get("blending"))
        parseEnum<Blending>(*v,
                            {{"none", Blending::None},
                             {"alpha", Blending::Alpha},
                             {"additive", Blending::Additive},
                             {"multiply", Blending::Multiply}},
                            out.blending);
    if (auto v = states.get("depthTest"))
        parseEnum<DepthTest>(*v,
                             {{"less", DepthTest::Less},
                              {"lequal", DepthTest::LessEqual},
                              {"equal", DepthTest::Equal},
                              {"always", DepthTest::Always}},
                             out.depthTest);
    if (auto v = states.get("depthWrite")) out.depthWrite = (*v == "true" || *v == "1");
    if (auto v = states.get("culling"))
        parseEnum<Culling>(
            *v, {{"back", Culling::Back}, {"front", Culling::Front}, {"none", Culling::None}},
            out.culling);
    if (auto v = states.get("sort"))
        parseEnum<SortType>(*v,
                            {{"background", SortType::Background},
                             {"opaque", SortType::Opaque},
                             {"alphaTest", SortType::AlphaTest},
                             {"transparent", SortType::Transparent},
                             {"overlay", SortType::Overlay}},
                            out.sort);
    if (auto v = states.get("alphaCutoff")) out.alphaCutoff = std::strtof(v->c_str(), nullptr);
    return ok;
}

const Material* MaterialLibrary::load(const std::string& packagePath,
                                      core::Diagnostics& diagnostics) {
    std::vector<std::string> chain;
    return resolve(packagePath, diagnostics, chain, {});
}

const Material* MaterialLibrary::resolve(const std::string& packagePath,
                                         core::Diagnostics& diagnostics,
                                         std::vector<std::string>& chain,
                                         const core::SourceLocation& referencedFrom) {
    if (auto it = m_resolved.find(packagePath); it != m_resolved.end()) return it->second.get();
    if (auto it = m_failed.find(packagePath); it != m_failed.end()) {
        diagnostics.append(it->second);
        return nullptr;
    }
    core::Diagnostics local;
    auto fail = [&]() -> const Material* {
        diagnostics.append(local);
        m_failed[packagePath] = local;
        return nullptr;
    };
    const File* source = file(packagePath, local, referencedFrom);
    if (!source) return fail();
    const io::XmlElement& root = source->document.root;
    auto material = std::make_unique<Material>();
    material->path = packagePath;
    material->lineage.push_back(packagePath);
    if (auto parent = root.attribute("parent"); parent && !parent->value.empty()) {
        core::SourceLocation where = source->document.locate(*parent);
        if (parent->value.find('#') != std::string::npos) {
            local.error(where, "a material's parent is a material file, not a state block");
            return fail();
        }
        if (std::find(chain.begin(), chain.end(), parent->value) != chain.end() ||
            parent->value == packagePath) {
            local.error(where, "material `" + packagePath + "` inherits from itself through `" +
                                   parent->value + "`");
            return fail();
        }
        chain.push_back(packagePath);
        const Material* base = resolve(parent->value, local, chain, where);
        chain.pop_back();
        if (!base) return fail();
        material->states = base->states;
        material->textures = base->textures;
        material->parameters = base->parameters;
        material->passes = base->passes;
        material->lineage.insert(material->lineage.end(), base->lineage.begin(),
                                 base->lineage.end());
    }
    material->isAbstract = root.get("abstract", "false") == "true";
    if (const io::XmlElement* states = root.firstChild("states")) {
        std::vector<std::string> stateChain;
        if (!applyStates(*source, *states, material->states, local, stateChain)) return fail();
    }
    for (const io::XmlElement* texture : root.childrenNamed("texture")) {
        MaterialTexture t;
        t.alias = texture->get("alias", "");
        t.file = texture->get("file", "");
        t.frames = std::max(1, std::atoi(texture->get("frames", "1").c_str()));
        t.fps = std::max(0.0f, std::strtof(texture->get("fps", "10").c_str(), nullptr));
        t.loop = texture->get("loop", "true") == "true" || texture->get("loop", "true") == "1";
        if (auto scroll = texture->get("scroll")) {
            std::istringstream in(*scroll);
            in >> t.scroll.x >> t.scroll.y;
            if (in.fail()) {
                local.error(source->document.locate(*texture->attribute("scroll")),
                            "scroll takes two numbers (UV units per second), e.g. `0.05 0`");
                return fail();
            }
        }
        if (auto problem = io::PackageFileSystem::checkPath(t.file)) {
            local.error(source->document.locate(*texture->attribute("file")), *problem);
            return fail();
        }
        material->textures[t.alias] = t;
    }
    for (const io::XmlElement* parameter : root.childrenNamed("parameter"))
        material->parameters[parameter->get("name", "")] = parameter->get("value", "");
    for (const io::XmlElement* element : root.childrenNamed("pass")) {
        std::string name = element->get("name", "");
        auto existing = std::find_if(material->passes.begin(), material->passes.end(),
                                     [&](const MaterialPass& p) { return p.name == name; });
        MaterialPass pass = existing != material->passes.end() ? *existing : MaterialPass{};
        pass.name = name;
        if (auto v = element->get("vertex")) pass.vertex = *v;
        if (auto v = element->get("fragment")) pass.fragment = *v;
        if (auto v = element->get("lighting")) pass.lighting = (*v == "true" || *v == "1");
        auto defines = element->childrenNamed("define");
        if (!defines.empty()) {
            pass.defines.clear();
            for (const io::XmlElement* d : defines)
                pass.defines.emplace_back(d->get("name", ""), d->get("value", ""));
        }
        if (pass.vertex.empty() || pass.fragment.empty()) {
            local.error(source->document.locate(*element),
                        "pass `" + name +
                            "` needs both a vertex and a fragment shader (its own or inherited)");
            return fail();
        }
        if (existing != material->passes.end())
            *existing = pass;
        else
            material->passes.push_back(pass);
    }
    if (!material->isAbstract && material->passes.empty()) {
        local.error(source->document.locate(root),
                    "material `" + packagePath +
                        "` has no pass: name a parent with passes or add a <pass>");
        return fail();
    }
    diagnostics.append(local);
    return m_resolved.emplace(packagePath, std::move(material)).first->second.get();
}

const io::XmlDocument* MaterialLibrary::document(const std::string& packagePath) const {
    auto it = m_parsed.find(packagePath);
    return it == m_parsed.end() || !it->second ? nullptr : &it->second->document;
}

namespace {

/** The `u<Name>` sampler uniforms a shader declares (with its includes expanded), as aliases:
 * `uDiffuse` -> `diffuse`. */
std::set<std::string> sampledAliases(const ShaderSource& source) {
    // Qualifiers may come first (`uniform highp sampler2D uDiffuse`).
    static const std::regex kSampler(R"(uniform\s+(?:\w+\s+)*?\w*sampler\w*\s+u(\w+))");
    // Bound by the renderer itself, never by a material's alias.
    static const std::set<std::string> kRenderer{
        "boxAttenuation", "haloAttenuation", "boxFalloff", "soundWaveforms",
        "soundGrid",      "soundEntries",    "source",     "glow"};
    std::set<std::string> aliases;
    for (auto it = std::sregex_iterator(source.text.begin(), source.text.end(), kSampler);
         it != std::sregex_iterator(); ++it) {
        std::string name = (*it)[1];
        name[0] = char(std::tolower(static_cast<unsigned char>(name[0])));
        if (!kRenderer.count(name)) aliases.insert(name);
    }
    return aliases;
}

} // namespace

void checkMaterial(const io::PackageFileSystem& files, const std::string& packagePath,
                   core::Diagnostics& diagnostics) {
    MaterialLibrary library(files);
    const Material* material = library.load(packagePath, diagnostics);
    const io::XmlDocument* document = library.document(packagePath);
    if (!material || !document) return;
    const io::XmlElement& root = document->root;

    // Shaders of every pass (inherited ones too); a missing one is reported where this file names
    // it.
    std::set<std::string> sampled;
    std::string samplers; // for the message
    for (const MaterialPass& pass : material->passes) {
        const io::XmlElement* own = nullptr;
        for (const io::XmlElement* e : root.childrenNamed("pass"))
            if (e->get("name", "") == pass.name) own = e;
        for (const auto& [attribute, shader] :
             {std::pair{"vertex", pass.vertex}, std::pair{"fragment", pass.fragment}}) {
            core::Diagnostics local;
            core::SourceLocation where{packagePath};
            if (own && own->attribute(attribute))
                where = document->locate(*own->attribute(attribute));
            else if (own)
                where = document->locate(*own);
            auto source = loadShaderSource(files, shader, pass.defines, local, where);
            if (own)
                diagnostics.append(
                    local); // inherited passes are checked with the file that defines them
            if (source)
                for (const std::string& alias : sampledAliases(*source))
                    sampled.insert(alias);
        }
    }
    for (const std::string& alias : sampled)
        samplers += (samplers.empty() ? "" : ", ") + alias;

    bool unknownOnly =
        material->isAbstract && material->passes.empty(); // a block library: nothing to sample
    for (const io::XmlElement* texture : root.childrenNamed("texture")) {
        std::string alias = texture->get("alias", "");
        std::string file = texture->get("file", "");
        if (!unknownOnly && !sampled.count(alias)) {
            const io::XmlAttribute* a = texture->attribute("alias");
            diagnostics.error(a ? document->locate(*a) : document->locate(*texture),
                              "texture alias `" + alias +
                                  "` is not sampled by this material's shaders" +
                                  (samplers.empty() ? std::string(" (they sample no textures)")
                                                    : " (they sample: " + samplers + ")"));
        }
        std::vector<std::string> needed{file};
        const std::string face = "_px.png";
        bool cube = alias == "sky" || alias.find("cube") != std::string::npos;
        if (cube && file.size() > face.size() && file.substr(file.size() - face.size()) == face) {
            std::string stem = file.substr(0, file.size() - face.size());
            for (const char* f : {"_nx", "_py", "_ny", "_pz", "_nz"})
                needed.push_back(stem + f + ".png");
        } else if (cube) {
            const io::XmlAttribute* a = texture->attribute("file");
            diagnostics.error(a ? document->locate(*a) : document->locate(*texture),
                              "a cube map is named by its +X face, a file ending in `_px.png`");
            continue;
        }
        for (const std::string& path : needed) {
            std::string error;
            if (!files.tryResolve(path, &error) || !files.exists(path)) {
                const io::XmlAttribute* a = texture->attribute("file");
                diagnostics.error(a ? document->locate(*a) : document->locate(*texture),
                                  "texture file `" + path + "` not found" +
                                      (error.empty() ? "" : ": " + error));
            }
        }
    }
}

} // namespace kage::render
