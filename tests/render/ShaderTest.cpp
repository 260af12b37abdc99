// GLSL loading: includes expanded, and compiler errors reported at the file and line that
// holds the mistake, including inside an included file.

#include "runtime/render/Shader.h"
#include "tests/render/RenderTestSupport.h"

#include <fstream>

using namespace kage;
using namespace kage::render;

namespace {

TEST(ShaderSource, IncludeIsExpandedAndLinesStayAttributable) {
    auto files = test::treePackages();
    core::Diagnostics d;
    auto source = loadShaderSource(files, "Base/shaders/lit.frag", {{"ALPHA_TEST", ""}}, d);
    ASSERT_TRUE(source) << d.toString();
    ASSERT_GE(source->files.size(), 3u);
    EXPECT_EQ(source->files[0], "Base/shaders/lit.frag");
    EXPECT_EQ(source->files[1], "Base/shaders/lighting.glsl");
    EXPECT_EQ(source->text.rfind("#version 330 core\n#define ALPHA_TEST 1\n", 0), 0u);
    EXPECT_NE(source->text.find("vec3 shadeLights("), std::string::npos);
}

TEST(ShaderSource, MissingIncludeIsReportedAtTheIncludeLine) {
    auto files = test::treePackages();
    core::Diagnostics d;
    auto source = assembleShaderSource("void f() {}\n#include \"Base/shaders/nothere.glsl\"\n",
                                       "Test/x.frag", {}, d, &files);
    EXPECT_FALSE(source);
    EXPECT_NE(d.toString().find(
                  "Test/x.frag:2:1: error: cannot include shader `Base/shaders/nothere.glsl`"),
              std::string::npos)
        << d.toString();
}

TEST(ShaderSource, MesaAndNvidiaLogsMapToFiles) {
    ShaderSource source;
    source.files = {"Base/shaders/a.frag", "Base/shaders/b.glsl"};
    core::Diagnostics d;
    EXPECT_EQ(
        reportShaderLog(
            "1:7(12): error: `foo' undeclared\n0(3) : error C1008: undefined variable \"x\"\n",
            source, core::Severity::Error, d),
        2);
    ASSERT_EQ(d.items().size(), 2u);
    EXPECT_EQ(d.items()[0].location.toString(), "Base/shaders/b.glsl:7:12");
    EXPECT_EQ(d.items()[1].location.toString(), "Base/shaders/a.frag:3");
}

TEST(ShaderProgram, CompileErrorInAnIncludedFileNamesThatFileAndLine) {
    auto& context = test::sharedContext(64, 64);
    ASSERT_TRUE(context.ok()) << context.error();
    std::filesystem::path root =
        std::filesystem::temp_directory_path() / ("kage-shader-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root / "Test" / "shaders");
    std::ofstream(root / "Test" / "shaders" / "broken.glsl")
        << "// helper\nfloat helper() {\n    return undefinedThing;\n}\n";
    std::ofstream(root / "Test" / "shaders" / "main.frag")
        << "#include \"Test/shaders/broken.glsl\"\nout vec4 c;\nvoid main() { c = vec4(helper()); "
           "}\n";
    std::ofstream(root / "Test" / "shaders" / "main.vert")
        << "void main() { gl_Position = vec4(0.0); }\n";
    io::PackageFileSystem files;
    files.addRoot(root.string());
    core::Diagnostics d;
    auto vs = loadShaderSource(files, "Test/shaders/main.vert", {}, d);
    auto fs = loadShaderSource(files, "Test/shaders/main.frag", {}, d);
    ASSERT_TRUE(vs && fs) << d.toString();
    EXPECT_FALSE(ShaderProgram::build(*vs, *fs, d));
    std::string text = d.toString();
    EXPECT_NE(text.find("Test/shaders/broken.glsl:3:"), std::string::npos) << text;
    EXPECT_NE(text.find("undefinedThing"), std::string::npos) << text;
    std::filesystem::remove_all(root);
}

TEST(ShaderProgram, EveryShippedPassCompiles) {
    auto& context = test::sharedContext(64, 64);
    ASSERT_TRUE(context.ok()) << context.error();
    auto files = test::treePackages();
    MaterialLibrary library(files);
    int programs = 0;
    for (const std::string& path : files.list("Base/materials", {".kmaterial"})) {
        core::Diagnostics d;
        const Material* m = library.load(path, d);
        ASSERT_TRUE(m) << d.toString();
        for (const MaterialPass& pass : m->passes) {
            for (const char* sound : {"", "KAGE_SOUND_WAVES", "KAGE_SOUND_WAVES_REFERENCE"}) {
                ShaderDefines defines = pass.defines;
                if (*sound) defines.emplace_back(sound, "1");
                auto vs = loadShaderSource(files, pass.vertex, defines, d);
                auto fs = loadShaderSource(files, pass.fragment, defines, d);
                ASSERT_TRUE(vs && fs) << d.toString();
                EXPECT_TRUE(ShaderProgram::build(*vs, *fs, d))
                    << path << " pass " << pass.name << ": " << d.toString();
                ++programs;
            }
        }
    }
    EXPECT_GE(programs, 3);
}

} // namespace
