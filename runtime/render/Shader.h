#pragma once

#include "runtime/core/Error.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kage::io {
class PackageFileSystem;
}

namespace kage::render {

/** `#define NAME VALUE` lines a pass adds in front of its shader files. */
using ShaderDefines = std::vector<std::pair<std::string, std::string>>;

/**
 * GLSL text assembled from package files. `#include "Base/shaders/lighting.glsl"` lines are
 * expanded in place, and `#line LINE FILE` directives keep every line attributable: GLSL's
 * source-string number is the index into `files`, so a compiler message `2:14(3): error: ...`
 * becomes `Base/shaders/lighting.glsl:14:3: error: ...`.
 */
struct ShaderSource {
    std::string text;
    std::vector<std::string> files; // package paths; index = GLSL source-string number
};

/**
 * Reads a shader file by package path, expands its includes (each file at most once per
 * chain; a cycle is an error) and puts `#version 330 core` and the defines first. A missing
 * file is reported at `includedFrom` (or at the include line).
 */
std::optional<ShaderSource> loadShaderSource(const io::PackageFileSystem& files,
                                             const std::string& packagePath,
                                             const ShaderDefines& defines,
                                             core::Diagnostics& diagnostics,
                                             const core::SourceLocation& includedFrom = {});
/** The same from text already in memory (tests, generated shaders); `name` is its file name. */
std::optional<ShaderSource> assembleShaderSource(const std::string& text, const std::string& name,
                                                 const ShaderDefines& defines,
                                                 core::Diagnostics& diagnostics,
                                                 const io::PackageFileSystem* files = nullptr);

/**
 * Turns a GL info log into diagnostics that name the shader file and line. Understands Mesa's
 * `FILE:LINE(COL): error: msg` and NVIDIA's `FILE(LINE) : error C0000: msg`; anything else is
 * reported at the shader's main file. Returns how many errors it added.
 */
int reportShaderLog(const std::string& log, const ShaderSource& source, core::Severity severity,
                    core::Diagnostics& diagnostics);

/**
 * A linked GLSL program (vertex + fragment). Needs a current GL 3.3 context. Uniform locations
 * are looked up once and cached.
 * \code
 * core::Diagnostics d;
 * auto program = ShaderProgram::build(vertexSource, fragmentSource, d); // null on error, d says
 * where program->use(); glUniform1f(program->uniform("uTime"), 1.5f); \endcode
 */
class ShaderProgram {
public:
    static std::unique_ptr<ShaderProgram>
    build(const ShaderSource& vertex, const ShaderSource& fragment, core::Diagnostics& diagnostics);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    unsigned id() const { return m_id; }
    void use() const;
    /** Location of a uniform, -1 when the program has none of that name (GL ignores -1). */
    int uniform(const std::string& name);

private:
    ShaderProgram() = default;
    unsigned m_id = 0;
    std::map<std::string, int, std::less<>> m_uniforms;
};

} // namespace kage::render
