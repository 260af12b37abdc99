#include "runtime/render/DrawContext.h"

#include "runtime/io/PackageFileSystem.h"

#include <glm/vec4.hpp>

#include <cctype>
#include <sstream>

namespace kage::render {

namespace {

glm::vec4 parseVec4(const std::string& text, glm::vec4 fallback) {
    std::istringstream in(text);
    glm::vec4 v = fallback;
    for (int i = 0; i < 4 && (in >> v[i]); ++i) {
    }
    return v;
}

} // namespace

DrawContext::DrawContext(const io::PackageFileSystem& files, MaterialLibrary& materials)
    : m_files(files), m_materials(materials), m_textures(files) {}

DrawContext::~DrawContext() {
    if (m_quadVao) {
        glDeleteBuffers(1, &m_quadBuffer);
        glDeleteVertexArrays(1, &m_quadVao);
    }
}

void DrawContext::initialize() {
    const float quad[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    glGenVertexArrays(1, &m_quadVao);
    glBindVertexArray(m_quadVao);
    glGenBuffers(1, &m_quadBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, m_quadBuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
}

MaterialProgram* DrawContext::program(const MaterialPass& pass, core::Diagnostics& diagnostics,
                                      const ShaderDefines& extra,
                                      const ShaderDefines::value_type* soundVariant) {
    ShaderDefines defines = pass.defines;
    defines.insert(defines.end(), extra.begin(), extra.end());
    if (soundVariant) defines.push_back(*soundVariant);
    std::string key = pass.vertex + "|" + pass.fragment;
    for (const auto& [n, v] : defines)
        key += "|" + n + "=" + v;
    if (auto it = m_programs.find(key); it != m_programs.end()) return it->second.get();
    core::Diagnostics local;
    std::unique_ptr<MaterialProgram> result;
    auto vs = loadShaderSource(m_files, pass.vertex, defines, local);
    auto fs = loadShaderSource(m_files, pass.fragment, defines, local);
    if (vs && fs) {
        if (auto shader = ShaderProgram::build(*vs, *fs, local)) {
            result = std::make_unique<MaterialProgram>();
            result->shader = std::move(shader);
            result->sound = soundVariant != nullptr;
        }
    }
    diagnostics.append(local);
    return m_programs.emplace(key, std::move(result)).first->second.get();
}

const Material* DrawContext::resolveMaterial(const std::string& path,
                                             core::Diagnostics& diagnostics) {
    core::Diagnostics local;
    const Material* material = m_materials.load(path, local);
    if (!m_reported[path]) diagnostics.append(local);
    m_reported[path] = true;
    return material && !material->isAbstract ? material : nullptr;
}

ShaderDefines DrawContext::textureDefines(const Material& material,
                                          core::Diagnostics& diagnostics) {
    ShaderDefines defines;
    for (const char* alias : {"diffuse", "normal", "specular", "map"}) {
        auto it = material.textures.find(alias);
        if (it == material.textures.end()) continue;
        Texture* t = m_textures.get(it->second.file, diagnostics);
        if (t && t->constant() && it->second.scroll == glm::vec2(0)) {
            std::string name = alias;
            for (char& c : name)
                c = char(std::toupper(static_cast<unsigned char>(c)));
            defines.emplace_back("KAGE_CONSTANT_" + name, "1");
        }
    }
    for (const char* alias : {"diffuse", "map"}) {
        auto it = material.textures.find(alias);
        if (it != material.textures.end() && it->second.frames > 1)
            defines.emplace_back(
                std::string("KAGE_FLIPBOOK_") + (alias[0] == 'd' ? "DIFFUSE" : "MAP"), "1");
    }
    auto diffuse = material.textures.find("diffuse"), specular = material.textures.find("specular");
    if (diffuse != material.textures.end() && specular != material.textures.end() &&
        diffuse->second.file == specular->second.file && diffuse->second.scroll == glm::vec2(0) &&
        diffuse->second.frames == 1)
        defines.emplace_back("KAGE_SPECULAR_FROM_DIFFUSE", "1");
    return defines;
}

void DrawContext::bindMaterial(MaterialProgram& p, const Material& material, double time,
                               core::Diagnostics& diagnostics) {
    ShaderProgram& s = *p.shader;
    static const std::map<std::string, int> kUnits{{"diffuse", kUnitDiffuse},
                                                   {"normal", kUnitNormal},
                                                   {"specular", kUnitSpecular},
                                                   {"map", kUnitMap}};
    int extra = kUnitExtra;
    for (const auto& [alias, texture] : material.textures) {
        auto unit = kUnits.find(alias);
        int u = unit != kUnits.end() ? unit->second : extra++;
        Texture::Kind kind = Texture::Kind::Texture2D;
        if (alias == "sky" || alias.find("cube") != std::string::npos) kind = Texture::Kind::Cube;
        Texture* t = m_textures.get(texture.file, diagnostics, kind);
        if (!t) continue;
        t->bind(u);
        std::string uniform = "u" + alias;
        uniform[1] = char(std::toupper(uniform[1]));
        glUniform1i(s.uniform(uniform), u);
        if (t->constant()) {
            glm::vec4 c = t->constantColour();
            glUniform4f(s.uniform(uniform + "Constant"), c.r, c.g, c.b, c.a);
        }
        if (alias == "diffuse")
            glUniform2f(s.uniform("uDiffuseScroll"), texture.scroll.x, texture.scroll.y);
        glUniform2f(s.uniform("u" + std::string(1, char(std::toupper(alias[0]))) + alias.substr(1) +
                              "Scroll"),
                    texture.scroll.x, texture.scroll.y);
    }
    glUniform1f(s.uniform("uSpecularPower"), material.number("specularPower", 32));
    glUniform1f(s.uniform("uGlowStrength"), material.number("glowStrength", 1));
    glUniform1f(s.uniform("uAlphaCutoff"), material.states.alphaCutoff);
    auto tint = material.parameters.find("tint");
    glm::vec4 t =
        tint == material.parameters.end() ? glm::vec4(1) : parseVec4(tint->second, glm::vec4(1));
    glUniform4f(s.uniform("uTint"), t.r, t.g, t.b, t.a);
    glUniform1f(s.uniform("uTime"), float(time));
    if (material.parameters.find("uvScale") == material.parameters.end())
        glUniform2f(s.uniform("uUvScale"), 1, 1);
    for (const auto& [name, value] : material.parameters) {
        if (name == "tint" || name == "specularPower" || name == "glowStrength") continue;
        int location =
            s.uniform("u" + std::string(1, char(std::toupper(name[0]))) + name.substr(1));
        if (location < 0) continue;
        // The number of values says the GLSL type: float, vec2, vec3 or vec4.
        std::istringstream in(value);
        float v[4] = {0, 0, 0, 0};
        int n = 0;
        while (n < 4 && (in >> v[n]))
            ++n;
        if (n == 1)
            glUniform1f(location, v[0]);
        else if (n == 2)
            glUniform2f(location, v[0], v[1]);
        else if (n == 3)
            glUniform3f(location, v[0], v[1], v[2]);
        else if (n == 4)
            glUniform4f(location, v[0], v[1], v[2], v[3]);
    }
}

void DrawContext::applyStates(const MaterialStates& st) {
    if (st.blending == Blending::None) {
        glDisable(GL_BLEND);
    } else {
        glEnable(GL_BLEND);
        if (st.blending == Blending::Alpha)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        else if (st.blending == Blending::Additive)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE);
        else
            glBlendFunc(GL_DST_COLOR, GL_ZERO);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(st.depthTest == DepthTest::Less        ? GL_LESS
                : st.depthTest == DepthTest::LessEqual ? GL_LEQUAL
                : st.depthTest == DepthTest::Equal     ? GL_EQUAL
                                                       : GL_ALWAYS);
    glDepthMask(st.depthWrite ? GL_TRUE : GL_FALSE);
    if (st.culling == Culling::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(st.culling == Culling::Back ? GL_BACK : GL_FRONT);
    }
}

} // namespace kage::render
