#include "Run.h"

#include <filesystem>
#include <fstream>
#include <regex>

using kage::test::runKage;
namespace fs = std::filesystem;

namespace {

const std::string kSource = KAGE_SOURCE_DIR;
const std::regex kLocated(R"(^[^:\n]+:[0-9]+:[0-9]+: (error|warning|note): .+$)");

void expectLocatedErrors(const kage::test::RunResult& r, const std::string& what) {
    EXPECT_FALSE(r.signaled) << what;
    EXPECT_EQ(r.exitCode, 1) << what << "\n" << r.err;
    std::istringstream lines(r.err);
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
        EXPECT_TRUE(std::regex_match(line, kLocated)) << what << ": `" << line << "`";
        ++count;
    }
    EXPECT_GE(count, 1) << what;
}

std::string writeTemp(const std::string& name, const std::string& content) {
    fs::path dir = fs::path(testing::TempDir()) / "kage-cli";
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << content;
    return (dir / name).string();
}

} // namespace

TEST(Cli, EveryCommandHasHelpAndUsageErrorsExitTwo) {
    for (const char* command : {"validate", "format", "play"}) {
        auto help = runKage(std::string(command) + " --help");
        EXPECT_EQ(help.exitCode, 0) << command;
        EXPECT_NE(help.out.find("usage: kage " + std::string(command)), std::string::npos)
            << command;
        auto bad = runKage(std::string(command) + " --no-such-option x");
        EXPECT_EQ(bad.exitCode, 2) << command << bad.err;
    }
    EXPECT_EQ(runKage("").exitCode, 2);
    EXPECT_EQ(runKage("--help").exitCode, 0);
    auto typo = runKage("valdate x");
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("did you mean `validate`"), std::string::npos);
    EXPECT_EQ(runKage("validate").exitCode, 2);
    EXPECT_EQ(
        runKage("play " + kSource + "/projects/SilenceOfNight --headless --ticks many").exitCode,
        2);
}

TEST(Cli, ShippedFilesValidateAndAreCanonical) {
    auto r = runKage("validate " + kSource + "/packages " + kSource + "/projects");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    auto p = runKage("validate --project " + kSource + "/projects/SilenceOfNight " + kSource +
                     "/packages");
    EXPECT_EQ(p.exitCode, 0) << p.err;
    auto f = runKage("format --check " + kSource + "/packages " + kSource + "/projects " + kSource +
                     "/schemas");
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    EXPECT_EQ(f.out, "");
}

TEST(Cli, PlayPrintsTheDemoReport) {
    auto r =
        runKage("play " + kSource + "/projects/SilenceOfNight --headless --ticks 30 --report json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* key :
         {"\"scene\":\"SilenceOfNight/scenes/Village.kscene\"", "\"entities\":", "\"ticks\":30",
          "\"seconds\":0.5", "\"components\":{", "\"Transform\":", "\"errors\":[]",
          // The guards' capsules stand on the ground, a 1 cm skin above it.
          "\"agents\":{\"Guard1\":{\"state\":\"StatePatrol\",\"position\":[-6,0.0099",
          "\"Guard2\":{\"state\":\"StatePatrol\"", "\"player\":{\"name\":\"Player\""})
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
    auto file = runKage("play " + kSource +
                        "/projects/SilenceOfNight/SilenceOfNight.kproject --scene "
                        "Reference/scenes/Modules.kscene --headless --report json");
    EXPECT_EQ(file.exitCode, 0) << file.err;
    EXPECT_NE(file.out.find("\"Lantern\":1"), std::string::npos) << file.out;
    auto missing = runKage(
        "play " + kSource +
        "/projects/SilenceOfNight --scene Base/scenes/Nope.kscene --headless --report json");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.out.find("\"errors\":[\""), std::string::npos);
}

TEST(Cli, MalformedInputGivesLocatedErrorsAndNeverASignal) {
    static const char kBinary[] = "\x7f"
                                  "ELF\x02\x01\x01\0\0\0garbage\xff\xfe\x80";
    std::string header = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    std::string good = kSource + "/packages/SilenceOfNight/scenes/Village.kscene";
    std::string goodText = kage::test::slurp(good);
    std::vector<std::pair<std::string, std::string>> cases = {
        {"truncated.kscene", goodText.substr(0, goodText.size() / 2)},
        {"wrong-root.kscene", header + "<scenery name=\"X\"/>\n"},
        {"unknown-component.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/Light\">\n            <component name=\"Lihgt\">\n              "
                  "  <property name=\"range\" value=\"3\"/>\n            </component>\n        "
                  "</entity>\n    </entities>\n</scene>\n"},
        {"unknown-type.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\">\n            "
                  "<component name=\"X\" type=\"Ligth\"/>\n        </entity>\n    "
                  "</entities>\n</scene>\n"},
        {"bad-number.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/Light\">\n            <component name=\"Light\">\n              "
                  "  <property name=\"range\" value=\"1O\"/>\n            </component>\n        "
                  "</entity>\n    </entities>\n</scene>\n"},
        {"duplicate-name.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/Light\"/>\n        <entity name=\"A\" "
                  "template=\"Base/Light\"/>\n    </entities>\n</scene>\n"},
        {"unknown-template.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/Lihgt\"/>\n    </entities>\n</scene>\n"},
        {"bad-reference.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/Camera\">\n            <component name=\"Camera\">\n            "
                  "    <property name=\"follow\" value=\"@Playr.Transform\"/>\n            "
                  "</component>\n        </entity>\n    </entities>\n</scene>\n"},
        {"escaping-path.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/StaticMesh\">\n            <component name=\"Mesh\">\n          "
                  "      <property name=\"mesh\" value=\"Base/../../../etc/passwd\"/>\n            "
                  "</component>\n        </entity>\n    </entities>\n</scene>\n"},
        {"missing-asset.kscene",
         header + "<scene name=\"S\">\n    <entities>\n        <entity name=\"A\" "
                  "template=\"Base/StaticMesh\">\n            <component name=\"Mesh\">\n          "
                  "      <property name=\"mesh\" value=\"Base/meshes/nothing.obj\"/>\n            "
                  "</component>\n        </entity>\n    </entities>\n</scene>\n"},
        {"cycle-a.ktemplate",
         header + "<template name=\"CycleA\">\n    <parent name=\"Local/CycleB\"/>\n</template>\n"},
        {"cycle-b.ktemplate",
         header + "<template name=\"CycleB\">\n    <parent name=\"Local/CycleA\"/>\n</template>\n"},
        {"doctype.kscene",
         header + "<!DOCTYPE scene [<!ENTITY boom \"x\">]>\n<scene name=\"&boom;\"/>\n"},
        {"entity.kscene", header + "<scene name=\"S\">&lol;</scene>\n"},
        {"binary.kscene", std::string(kBinary, sizeof kBinary - 1)},
        {"empty.kscene", ""},
        {"bad-project.kproject",
         header + "<project name=\"P\" startScene=\"Base/scenes/none.kscene\">\n    <package "
                  "name=\"Bsae\"/>\n</project>\n"},
    };
    std::string deep = header;
    for (int i = 0; i < 5000; ++i)
        deep += "<scene>";
    cases.push_back({"deep.kscene", deep});
    std::string huge(51u * 1024u * 1024u, ' ');
    huge.replace(0, 7, "<scene>");
    cases.push_back({"huge.kscene", huge});
    for (const auto& [name, content] : cases) {
        std::string path = writeTemp(name, content);
        if (name.rfind("cycle-", 0) == 0) continue; // checked together below
        expectLocatedErrors(runKage("validate " + path), name);
    }
    fs::path dir = fs::path(testing::TempDir()) / "kage-cli";
    auto cycle = runKage("validate " + (dir / "cycle-a.ktemplate").string() + " " +
                         (dir / "cycle-b.ktemplate").string());
    expectLocatedErrors(cycle, "cycle");
    EXPECT_NE(cycle.err.find("template inheritance cycle"), std::string::npos) << cycle.err;
    auto typo = runKage("validate " + (dir / "unknown-template.kscene").string());
    EXPECT_NE(typo.err.find("unknown-template.kscene:4:9: error: unknown template `Base/Lihgt` — "
                            "did you mean `Base/Light`?"),
              std::string::npos)
        << typo.err;
    auto number = runKage("validate " + (dir / "bad-number.kscene").string());
    EXPECT_NE(number.err.find("bad-number.kscene:6:40: error:"), std::string::npos) << number.err;
    auto format = runKage("format --check " + (dir / "truncated.kscene").string());
    expectLocatedErrors(format, "format of a broken file");
}

TEST(Cli, FormatReloadFormatChangesNothing) {
    fs::path dir = fs::path(testing::TempDir()) / "kage-format";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string messy = "<scene name='S'   ><entities>\r\n<entity name=\"A\" "
                        "template=\"Base/Light\"><component name=\"Light\"><property "
                        "name=\"range\"\n value=\"3\"/></component></entity></entities></scene>";
    std::ofstream(dir / "messy.kscene") << messy;
    auto check = runKage("format --check " + dir.string());
    EXPECT_EQ(check.exitCode, 1);
    EXPECT_NE(check.out.find("messy.kscene"), std::string::npos);
    EXPECT_EQ(runKage("format " + dir.string()).exitCode, 0);
    std::string once = kage::test::slurp((dir / "messy.kscene").string());
    EXPECT_EQ(runKage("format --check " + dir.string()).exitCode, 0);
    EXPECT_EQ(runKage("format " + dir.string()).exitCode, 0);
    EXPECT_EQ(kage::test::slurp((dir / "messy.kscene").string()), once);
    EXPECT_EQ(runKage("validate " + (dir / "messy.kscene").string()).exitCode, 0);
}
