#include "runtime/render/Shader.h"

#include "runtime/io/File.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Gl.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace kage::render {

namespace {

constexpr std::size_t kMaxShaderBytes = 4u * 1024u * 1024u;
constexpr int kMaxIncludeDepth = 16;

struct Assembler {
    const io::PackageFileSystem* files = nullptr;
    ShaderSource out;
    std::vector<std::string> chain;
    core::Diagnostics* diagnostics = nullptr;
    bool ok = true;

    int fileIndex(const std::string& name) {
        for (std::size_t i = 0; i < out.files.size(); ++i)
            if (out.files[i] == name) return int(i);
        out.files.push_back(name);
        return int(out.files.size() - 1);
    }

    void append(const std::string& text, const std::string& name) {
        int index = fileIndex(name);
        chain.push_back(name);
        out.text += "#line 1 " + std::to_string(index) + "\n";
        std::istringstream lines(text);
        std::string line;
        int number = 0;
        static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
        while (std::getline(lines, line)) {
            ++number;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            std::smatch match;
            if (std::regex_match(line, match, include)) {
                std::string target = match[1].str();
                core::SourceLocation where{name, number, int(line.find('#')) + 1};
                if (std::find(chain.begin(), chain.end(), target) != chain.end()) {
                    diagnostics->error(where,
                                       "shader include cycle: `" + target + "` includes itself");
                    ok = false;
                } else if (int(chain.size()) >= kMaxIncludeDepth) {
                    diagnostics->error(where, "shader includes nested deeper than " +
                                                  std::to_string(kMaxIncludeDepth));
                    ok = false;
                } else if (!files) {
                    diagnostics->error(where,
                                       "cannot include `" + target + "`: no package file system");
                    ok = false;
                } else {
                    std::string error;
                    auto file = files->tryResolve(target, &error);
                    std::optional<std::string> text;
                    if (file) text = io::readTextFile(*file, kMaxShaderBytes, &error);
                    if (!text) {
                        diagnostics->error(where,
                                           "cannot include shader `" + target + "`: " + error);
                        ok = false;
                    } else {
                        append(*text, target);
                    }
                }
                out.text +=
                    "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
                continue;
            }
            out.text += line;
            out.text += '\n';
        }
        chain.pop_back();
    }
};

std::string header(const ShaderDefines& defines) {
    std::string text = "#version 330 core\n";
    for (const auto& [name, value] : defines)
        text += "#define " + name + " " + (value.empty() ? "1" : value) + "\n";
    return text;
}

} // namespace

std::optional<ShaderSource> assembleShaderSource(const std::string& text, const std::string& name,
                                                 const ShaderDefines& defines,
                                                 core::Diagnostics& diagnostics,
                                                 const io::PackageFileSystem* files) {
    Assembler assembler;
    assembler.files = files;
    assembler.diagnostics = &diagnostics;
    assembler.out.text = header(defines);
    assembler.append(text, name);
    if (!assembler.ok) return std::nullopt;
    return std::move(assembler.out);
}

std::optional<ShaderSource> loadShaderSource(const io::PackageFileSystem& files,
                                             const std::string& packagePath,
                                             const ShaderDefines& defines,
                                             core::Diagnostics& diagnostics,
                                             const core::SourceLocation& includedFrom) {
    std::string error;
    auto file = files.tryResolve(packagePath, &error);
    std::optional<std::string> text;
    if (file) text = io::readTextFile(*file, kMaxShaderBytes, &error);
    if (!text) {
        core::SourceLocation where =
            includedFrom.file.empty() ? core::SourceLocation{packagePath} : includedFrom;
        diagnostics.error(where, "cannot read shader `" + packagePath + "`: " + error);
        return std::nullopt;
    }
    return assembleShaderSource(*text, packagePath, defines, diagnostics, &files);
}

int reportShaderLog(const std::string& log, const ShaderSource& source, core::Severity severity,
                    core::Diagnostics& diagnostics) {
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(error|warning)\s*:?\s*(.*)$)");
    static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(error|warning)\s*\w*\s*:\s*(.*)$)");
    std::istringstream lines(log);
    std::string line;
    int added = 0;
    auto fileName = [&](int index) {
        return index >= 0 && index < int(source.files.size())
                   ? source.files[std::size_t(index)]
                   : (source.files.empty() ? std::string("shader") : source.files[0]);
    };
    while (std::getline(lines, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::smatch m;
        core::Diagnostic d;
        d.severity = severity;
        if (std::regex_match(line, m, mesa)) {
            d.location = {fileName(std::stoi(m[1].str())), std::stoi(m[2].str()),
                          std::stoi(m[3].str())};
            if (m[4].str() == "warning") d.severity = core::Severity::Warning;
            d.message = m[5].str();
        } else if (std::regex_match(line, m, nvidia)) {
            d.location = {fileName(std::stoi(m[1].str())), std::stoi(m[2].str()), 0};
            if (m[3].str() == "warning") d.severity = core::Severity::Warning;
            d.message = m[4].str();
        } else {
            d.location = {fileName(0)};
            d.message = line;
        }
        if (d.severity == core::Severity::Error) ++added;
        diagnostics.add(d);
    }
    return added;
}

namespace {

unsigned compile(GLenum stage, const ShaderSource& source, core::Diagnostics& diagnostics) {
    GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        if (reportShaderLog(log.c_str(), source, core::Severity::Error, diagnostics) == 0)
            diagnostics.error({source.files.empty() ? "shader" : source.files[0]},
                              "shader failed to compile");
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

} // namespace

std::unique_ptr<ShaderProgram> ShaderProgram::build(const ShaderSource& vertex,
                                                    const ShaderSource& fragment,
                                                    core::Diagnostics& diagnostics) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertex, diagnostics);
    GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, diagnostics);
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        if (fs) glDeleteShader(fs);
        return nullptr;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glBindAttribLocation(program, 0, "aPosition");
    glBindAttribLocation(program, 1, "aNormal");
    glBindAttribLocation(program, 2, "aTangent");
    glBindAttribLocation(program, 3, "aUv");
    glBindAttribLocation(program, 4, "aColour");
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        std::string where = (vertex.files.empty() ? "vertex" : vertex.files[0]) + " + " +
                            (fragment.files.empty() ? "fragment" : fragment.files[0]);
        diagnostics.error({fragment.files.empty() ? "shader" : fragment.files[0]},
                          "shader program (" + where +
                              ") failed to link: " + std::string(log.c_str()));
        glDeleteProgram(program);
        return nullptr;
    }
    std::unique_ptr<ShaderProgram> result(new ShaderProgram());
    result->m_id = program;
    return result;
}

ShaderProgram::~ShaderProgram() {
    if (m_id) glDeleteProgram(m_id);
}

void ShaderProgram::use() const {
    glUseProgram(m_id);
}

int ShaderProgram::uniform(const std::string& name) {
    auto it = m_uniforms.find(name);
    if (it != m_uniforms.end()) return it->second;
    int location = glGetUniformLocation(m_id, name.c_str());
    m_uniforms.emplace(name, location);
    return location;
}

} // namespace kage::render
