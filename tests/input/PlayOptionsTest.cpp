// kage play's input and headless options end to end: --input errors located with exit 1, the
// trace's exact format, --seconds, --seed, usage errors (exit 2), and the same input and seed
// giving the same hash.

#include "../e2e/Run.h"
#include "InputTree.h"

#include <regex>
#include <sstream>

using kage::test::runKage;
namespace fs = std::filesystem;

namespace {

const std::string kSource = KAGE_SOURCE_DIR;
const std::string kProject = kSource + "/projects/SilenceOfNight";
const std::regex kLocated(R"(^[^:\n]+:[0-9]+:[0-9]+: error: .+$)");

std::string firstLine(const std::string& text) {
    return text.substr(0, text.find('\n'));
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> all;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        all.push_back(line);
    return all;
}

/** The value of `"key":` in a one-line JSON report, up to the next comma or brace. */
std::string field(const std::string& json, const std::string& key) {
    auto at = json.find("\"" + key + "\":");
    if (at == std::string::npos) return "";
    at += key.size() + 3;
    return json.substr(at, json.find_first_of(",}", at) - at);
}

fs::path inputFile(const std::string& name, const std::string& content) {
    fs::path file =
        fs::path(testing::TempDir()) / ("kage-input-cli-" + std::to_string(getpid())) / name;
    kage::test::writeFile(file, content);
    return file;
}

} // namespace

TEST(PlayInput, AMalformedInputFileExits1WithALocatedError) {
    fs::path file =
        inputFile("malformed.kinput", "<input>\n    <action t=\"0\" name=\"Run\"\n</input>\n");
    auto r = runKage("play " + kProject + " --headless --input " + file.string());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    std::string first = firstLine(r.err);
    EXPECT_TRUE(std::regex_match(first, kLocated)) << r.err;
    EXPECT_EQ(first.rfind(file.string() + ":", 0), 0u) << first;
}

TEST(PlayInput, AnUnknownActionExits1WithTheClosestName) {
    fs::path file =
        inputFile("unknown.kinput", "<input>\n"
                                    "    <look t=\"0\" yaw=\"90\"/>\n"
                                    "    <action t=\"0.5\" name=\"Sneek\" value=\"1\"/>\n"
                                    "</input>\n");
    auto r = runKage("play " + kProject + " --headless --report json --input " + file.string());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    std::string first = firstLine(r.err);
    EXPECT_TRUE(std::regex_match(first, kLocated)) << r.err;
    EXPECT_EQ(first.rfind(file.string() + ":3:21: error: unknown action `Sneek`", 0), 0u) << first;
    EXPECT_NE(first.find("did you mean `Sneak`?"), std::string::npos) << first;
    EXPECT_NE(r.out.find("unknown action `Sneek`"), std::string::npos) << r.out; // in "errors"
}

TEST(PlayInput, AMissingInputFileExits1) {
    auto r = runKage("play " + kProject + " --headless --input /nonexistent/walk.kinput");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("/nonexistent/walk.kinput"), std::string::npos) << r.err;
}

TEST(PlayInput, TheTraceHasTheExactHeaderAndOneRowPerTickPerTrackedEntity) {
    fs::path trace =
        fs::path(testing::TempDir()) / ("kage-trace-" + std::to_string(getpid()) + ".csv");
    fs::remove(trace);
    auto r = runKage("play " + kProject + " --headless --ticks 7 --report json --trace " +
                     trace.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> rows = lines(kage::test::slurp(trace.string()));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.front(), "tick,entity,x,y,z,state");
    // The demo has two guards and (until the player controller lands) no player: one row per
    // agent per tick, plus one for the player when the report has one.
    bool player = field(r.out, "player") != "null";
    std::size_t perTick = 2 + (player ? 1 : 0);
    ASSERT_EQ(rows.size(), 1 + 7 * perTick) << kage::test::slurp(trace.string());
    const std::regex row(
        R"(^([0-9]+),([A-Za-z0-9_]+),(-?[0-9.e+-]+),(-?[0-9.e+-]+),(-?[0-9.e+-]+),(.*)$)");
    for (std::size_t i = 1; i < rows.size(); ++i) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(rows[i], m, row)) << rows[i];
        EXPECT_EQ(m[1].str(), std::to_string((i - 1) / perTick)) << rows[i];
    }
    // Each tick: the player (state empty), then the agents by name; the last tick's rows are
    // the positions the report ends with, written the same way.
    for (std::size_t tick = 0; tick < 7; ++tick) {
        std::size_t at = 1 + tick * perTick;
        std::string prefix = std::to_string(tick) + ",";
        if (player) {
            EXPECT_EQ(rows[at].rfind(prefix + "Player,", 0), 0u) << rows[at];
            EXPECT_EQ(rows[at].back(), ',') << rows[at]; // state empty
        }
        EXPECT_EQ(rows[at + perTick - 2].rfind(prefix + "Guard1,", 0), 0u);
        EXPECT_EQ(rows[at + perTick - 1].rfind(prefix + "Guard2,", 0), 0u);
        EXPECT_NE(rows[at + perTick - 1].find(",StatePatrol"), std::string::npos);
    }
    auto position = [&](const std::string& key) { // "[x,y,z]" of the report → "x,y,z"
        auto at = r.out.find(key);
        at = r.out.find("\"position\":[", at) + 12;
        return r.out.substr(at, r.out.find(']', at) - at);
    };
    EXPECT_EQ(rows.back(), "6,Guard2," + position("\"Guard2\":") + ",StatePatrol");
    if (player) {
        EXPECT_EQ(rows[rows.size() - perTick], "6,Player," + position("\"player\":") + ",");
    }
}

TEST(PlayInput, SecondsConvertToTicksByTheStepRateRoundingUp) {
    auto one = runKage("play " + kProject + " --headless --seconds 1 --report json");
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_EQ(field(one.out, "ticks"), "60");
    EXPECT_EQ(field(one.out, "seconds"), "1");
    auto bit = runKage("play " + kProject + " --headless --seconds 0.01 --report json");
    ASSERT_EQ(bit.exitCode, 0) << bit.err;
    EXPECT_EQ(field(bit.out, "ticks"), "1");
    auto tenth = runKage("play " + kProject + " --headless --seconds 0.1 --report json");
    EXPECT_EQ(field(tenth.out, "ticks"), "6");
}

TEST(PlayInput, UsageErrorsExit2) {
    for (const char* args :
         {" --headless --ticks 5 --seconds 1", " --headless --seconds -1",
          " --headless --seconds 1e3", " --headless --seed -3",
          " --headless --seed 18446744073709551616", " --headless --seed x", " --headless --fly",
          " --seconds 1", " --trace t.csv", " --headless --input"}) {
        auto r = runKage("play " + kProject + args);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
        EXPECT_NE(r.err.find("usage: kage play"), std::string::npos) << args;
    }
}

TEST(PlayInput, TheSeedIsReported) {
    auto r = runKage("play " + kProject +
                     " --headless --ticks 1 --seed 18446744073709551615 "
                     "--report json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(field(r.out, "seed"), "18446744073709551615");
}

TEST(PlayInput, TheSameInputAndSeedGiveTheSameHashAndOtherInputAnother) {
    // The test map's Nudge moves the Dummy (a command line): the input reaches the world, so the
    // hash sees it.
    fs::path root = kage::test::writeTree("cli-hash", kage::test::inputTestTree());
    std::string project = (root / "projects/Game").string();
    fs::path nudge = inputFile("nudge.kinput", "<input>\n"
                                               "    <look t=\"0\" yaw=\"45\"/>\n"
                                               "    <action t=\"0.5\" name=\"Nudge\"/>\n"
                                               "    <action t=\"0.75\" name=\"Hurt\"/>\n"
                                               "</input>\n");
    fs::path later = inputFile("later.kinput", "<input>\n"
                                               "    <action t=\"0.75\" name=\"Nudge\"/>\n"
                                               "</input>\n");
    auto run = [&](const fs::path& input, const char* seed) {
        auto r = runKage("play " + project + " --headless --seconds 1 --seed " + seed +
                         " --report json --input " + input.string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return field(r.out, "hash");
    };
    std::string first = run(nudge, "7");
    ASSERT_EQ(first.size(), 18u) << first; // "0123456789abcdef" with its quotes
    EXPECT_EQ(run(nudge, "7"), first);
    EXPECT_NE(run(later, "7"), first);
    auto none = runKage("play " + project + " --headless --seconds 1 --seed 7 --report json");
    EXPECT_NE(field(none.out, "hash"), first);
}

TEST(PlayInput, ValidateAndFormatKnowTheInputKinds) {
    fs::path script = inputFile("typo.kinput", "<input>\n"
                                               "    <action t=\"0\" name=\"Jmup\"/>\n"
                                               "</input>\n");
    auto v = runKage("validate --project " + kProject + " " + script.string());
    EXPECT_EQ(v.exitCode, 1) << v.err;
    EXPECT_EQ(firstLine(v.err).rfind(script.string() + ":2:19: error: unknown action `Jmup`", 0),
              0u)
        << v.err;
    fs::path map =
        inputFile("typo.kinputmap", "<inputmap name=\"M\">\n"
                                    "    <action name=\"Jump\"><key name=\"Spcae\"/></action>\n"
                                    "</inputmap>\n");
    auto m = runKage("validate " + map.string());
    EXPECT_EQ(m.exitCode, 1) << m.err;
    EXPECT_NE(m.err.find(map.string() + ":2:30: error: unknown key `Spcae` — did you mean "
                                        "`Space`?"),
              std::string::npos)
        << m.err;
    // Neither file is canonical (no XML declaration): format --check says so, and a folder
    // holding them is searched for both kinds.
    auto f = runKage("format --check " + script.parent_path().string());
    EXPECT_EQ(f.exitCode, 1);
    EXPECT_NE(f.out.find("typo.kinput\n"), std::string::npos) << f.out;
    EXPECT_NE(f.out.find("typo.kinputmap"), std::string::npos) << f.out;
    auto shipped = runKage("validate " + kSource + "/packages/Base/input");
    EXPECT_EQ(shipped.exitCode, 0) << shipped.err;
}

TEST(PlayInput, ABrokenInputMapIsRefusedByPlayAndValidateWithTheSameFirstError) {
    std::string broken = kage::test::kXmlHeader +
                         "<inputmap name=\"Broken\">\n"
                         "    <action name=\"Jump\"><key name=\"Spcae\"/></action>\n"
                         "</inputmap>\n";
    fs::path root = kage::test::writeTree("cli-broken-map", kage::test::inputTestTree(),
                                          {{"packages/Game/input/test.kinputmap", broken}});
    std::string project = (root / "projects/Game").string();
    auto play = runKage("play " + project + " --headless --ticks 1");
    auto validate = runKage("validate " + project + "/Game.kproject");
    EXPECT_EQ(play.exitCode, 1) << play.err;
    EXPECT_EQ(validate.exitCode, 1) << validate.err;
    std::string expected = (root / "packages/Game/input/test.kinputmap").string() +
                           ":3:30: error: unknown key `Spcae` — did you mean `Space`?";
    EXPECT_EQ(firstLine(play.err), expected);
    EXPECT_EQ(firstLine(validate.err), expected);

    // A setting naming no file: located at the setting's value in the project.
    fs::path missing = kage::test::writeTree("cli-missing-map", kage::test::inputTestTree(),
                                             {{"packages/Game/input/test.kinputmap", ""}});
    auto none = runKage("play " + (missing / "projects/Game").string() + " --headless");
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_EQ(firstLine(none.err).rfind((missing / "projects/Game/Game.kproject").string() +
                                            ":5:30: error: input map "
                                            "`Game/input/test.kinputmap`",
                                        0),
              0u)
        << none.err;
}

TEST(PlayInput, TheIssuesScriptWalksTheDemoPlayerAlongPlusX) {
    // yaw 90 faces +X: half a second walking, then sneaking, for two seconds in all. The player
    // controller reads the actions the input system wrote; without the script it stands still.
    fs::path walk =
        inputFile("walk.kinput", "<input>\n"
                                 "    <look t=\"0\" yaw=\"90\"/>\n"
                                 "    <action t=\"0\" name=\"MoveForward\" value=\"1\"/>\n"
                                 "    <action t=\"0.5\" name=\"Sneak\" value=\"1\"/>\n"
                                 "    <action t=\"4\" name=\"MoveForward\" value=\"0\"/>\n"
                                 "</input>\n");
    auto position = [](const std::string& json) {
        auto at = json.find("\"player\":{");
        if (at == std::string::npos) return std::string();
        at = json.find("\"position\":[", at) + 12;
        return json.substr(at, json.find(']', at) - at);
    };
    auto still = runKage("play " + kProject + " --headless --seconds 2 --report json");
    auto walked = runKage("play " + kProject + " --headless --seconds 2 --report json --input " +
                          walk.string());
    ASSERT_EQ(walked.exitCode, 0) << walked.err;
    std::string from = position(still.out), to = position(walked.out);
    if (from.empty()) GTEST_SKIP() << "the demo scene has no player";
    float x0 = 0, x1 = 0, z0 = 0, z1 = 0;
    ASSERT_EQ(std::sscanf(from.c_str(), "%f,%*f,%f", &x0, &z0), 2) << from;
    ASSERT_EQ(std::sscanf(to.c_str(), "%f,%*f,%f", &x1, &z1), 2) << to;
    EXPECT_GT(x1 - x0, 1.0f) << from << " → " << to;
    EXPECT_NEAR(z1, z0, 1e-3f) << from << " → " << to;
}
