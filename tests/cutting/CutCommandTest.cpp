// `kage cut` end to end: files in, OBJ pieces and the JSON report out, exit codes.

#include "tests/cutting/CutCorpus.h"
#include "tests/e2e/Run.h"

#include "runtime/core/Error.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace kage;

namespace {

std::string writeMesh(const geometry::Mesh& mesh, const std::string& name) {
    std::string path = testing::TempDir() + name;
    core::Diagnostics d;
    EXPECT_TRUE(geometry::saveObj(mesh, path, d)) << d.toString();
    return path;
}

std::vector<double> numbersAfter(const std::string& json, const std::string& key) {
    std::vector<double> values;
    std::regex re("\"" + key + "\":(-?[0-9.eE+-]+)");
    for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator();
         ++it)
        values.push_back(std::stod((*it)[1]));
    return values;
}

} // namespace

TEST(CutCommand, HollowBoxPiecesAreClosedAndAddUp) {
    std::string mesh = writeMesh(cutting::corpus::hollowBox(), "hollow_box.obj");
    std::string out = testing::TempDir() + "cut-hollow";
    std::filesystem::remove_all(out);
    test::RunResult r =
        test::runKage("cut " + mesh + " --plane 0,0.1,0,0,3,0 --out " + out +
                      " --fixed-point 0.5,-0.5,0.5 --uv-region 0.5,0.5,0.6,0.55 --report json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"cap_loops\":2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"holes\":1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"ms\":"), std::string::npos);
    // One cut without --bench: no first cut to tell from the steady ones.
    EXPECT_EQ(r.out.find("\"first_ms\":"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"bench_cuts\":"), std::string::npos) << r.out;
    std::vector<double> volumes = numbersAfter(r.out, "volume");
    std::vector<double> input = numbersAfter(r.out, "input_volume");
    ASSERT_EQ(volumes.size(), 2u);
    ASSERT_EQ(input.size(), 1u);
    EXPECT_NEAR(volumes[0] + volumes[1], input[0], 1e-6 * input[0]);
    EXPECT_NEAR(volumes[0], 0.4 - 0.6 * 0.6 * 0.2,
                1e-5); // above y = 0.1: the slab minus its share of the cavity
    // The piece below holds the fixed (bottom corner) point.
    EXPECT_NE(r.out.find("\"side\":\"below\",\"triangles\""), std::string::npos);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\"holds_fixed_point\":true")));

    double sum = 0;
    for (int i = 0; i < 2; ++i) {
        std::string file = out + "/piece_" + std::to_string(i) + ".obj";
        std::string text = test::slurp(file);
        EXPECT_NE(text.find("\nf "), std::string::npos);
        EXPECT_TRUE(std::regex_search(text, std::regex("\nf [0-9]+/[0-9]+/[0-9]+ ")))
            << "f v/vt/vn corners";
        core::Diagnostics d;
        auto piece = geometry::importMesh(file, d);
        ASSERT_TRUE(piece) << d.toString();
        EXPECT_TRUE(piece->topology().isClosed()) << file;
        EXPECT_TRUE(piece->topology().isConsistentlyOriented()) << file;
        sum += geometry::signedVolume(*piece);
    }
    EXPECT_NEAR(sum, input[0], 1e-5 * input[0]);
    EXPECT_FALSE(std::filesystem::exists(out + "/piece_2.obj"));
}

TEST(CutCommand, BenchCutsNTimesAndReportsTheFirstAndTheMedian) {
    std::string mesh = writeMesh(cutting::corpus::hollowBox(), "hollow_box_bench.obj");
    std::string out = testing::TempDir() + "cut-bench";
    std::string once = testing::TempDir() + "cut-bench-once";
    std::filesystem::remove_all(out);
    std::filesystem::remove_all(once);
    const std::string args = " --plane 0,0.1,0,0,3,0 --fixed-point 0.5,-0.5,0.5 --report json";
    test::RunResult bench = test::runKage("cut " + mesh + args + " --out " + out + " --bench 3");
    ASSERT_EQ(bench.exitCode, 0) << bench.err;
    EXPECT_EQ(numbersAfter(bench.out, "bench_cuts"), std::vector<double>{3}) << bench.out;
    std::vector<double> ms = numbersAfter(bench.out, "ms");
    std::vector<double> first = numbersAfter(bench.out, "first_ms");
    ASSERT_EQ(ms.size(), 1u) << bench.out;
    ASSERT_EQ(first.size(), 1u) << bench.out; // the cold first cut, beside the steady median
    EXPECT_GE(ms[0], 0.0);
    EXPECT_GE(first[0], 0.0);

    // The pieces and figures are those of one cut.
    test::RunResult single = test::runKage("cut " + mesh + args + " --out " + once);
    ASSERT_EQ(single.exitCode, 0) << single.err;
    EXPECT_EQ(numbersAfter(bench.out, "volume"), numbersAfter(single.out, "volume"));
    for (int i = 0; i < 2; ++i) {
        const std::string file = "/piece_" + std::to_string(i) + ".obj";
        EXPECT_EQ(test::slurp(out + file), test::slurp(once + file)) << file;
    }

    // Without --report: one line with both times.
    test::RunResult plain =
        test::runKage("cut " + mesh + " --plane 0,0.1,0,0,3,0 --out " + out + " --bench 2");
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_NE(plain.out.find("2 cut(s): ms "), std::string::npos) << plain.out;
    EXPECT_NE(plain.out.find("first_ms "), std::string::npos) << plain.out;

    for (const char* bad : {"0", "-1", "x", "2.5", ""})
        EXPECT_EQ(
            test::runKage("cut " + mesh + " --plane 0,0.1,0,0,3,0 --out " + out + " --bench " + bad)
                .exitCode,
            2)
            << "--bench " << bad;
}

TEST(CutCommand, MissNonManifoldAndUsage) {
    std::string torus = writeMesh(geometry::makeTorus(1.0f, 0.3f, 24, 12), "torus.obj");
    std::string out = testing::TempDir() + "cut-miss";
    std::filesystem::remove_all(out);
    test::RunResult miss =
        test::runKage("cut " + torus + " --plane 0,5,0,0,1,0 --out " + out + " --report json");
    EXPECT_EQ(miss.exitCode, 0) << miss.err;
    EXPECT_NE(miss.out.find("\"cut\":false"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(out + "/piece_0.obj"));
    EXPECT_FALSE(std::filesystem::exists(out + "/piece_1.obj"));

    test::RunResult nonManifold =
        test::runKage("cut " KAGE_SOURCE_DIR
                      "/packages/Reference/meshes/nonmanifold.obj --plane 0,0,0,0,1,0 --out " +
                      out);
    EXPECT_EQ(nonManifold.exitCode, 1);
    EXPECT_NE(
        nonManifold.err.find("nonmanifold.obj:11:1: error: this face is on a non-manifold edge"),
        std::string::npos)
        << nonManifold.err;

    EXPECT_EQ(test::runKage("cut " + torus + " --plane 0,0,0,0,1 --out " + out).exitCode, 2);
    EXPECT_EQ(test::runKage("cut " + torus + " --plane 0,0,0,0,0,0 --out " + out).exitCode, 2);
    EXPECT_EQ(test::runKage("cut " + torus + " --plane 0,0,0,0,1,0").exitCode, 2);
    EXPECT_EQ(test::runKage("cut " + torus + " --plane 0,0,0,0,1,0 --out " + out + " --report xml")
                  .exitCode,
              2);
    EXPECT_EQ(test::runKage("cut --plane 0,0,0,0,1,0 --out " + out).exitCode, 2);
    EXPECT_EQ(test::runKage("cut /no/such/file.obj --plane 0,0,0,0,1,0 --out " + out).exitCode, 1);
    EXPECT_EQ(test::runKage("cut --help").exitCode, 0);
}

namespace {

geometry::Mesh moved(geometry::Mesh m, const glm::vec3& by) {
    for (glm::vec3& p : m.positions)
        p += by;
    return m;
}

std::vector<std::string> filesIn(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/** The `closed` flags of the report, in piece order. */
std::vector<bool> closedFlags(const std::string& json) {
    std::vector<bool> flags;
    std::regex re("\"closed\":(true|false)");
    for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator();
         ++it)
        flags.push_back((*it)[1] == "true");
    return flags;
}

} // namespace

TEST(CutCommand, AnEarlierCutsExtraPiecesAreRemovedAndOtherFilesKept) {
    geometry::Mesh two = geometry::makeBox({1.0f, 1.0f, 1.0f}, 1);
    two.append(moved(geometry::makeBox({1.0f, 1.0f, 1.0f}, 1), {3.0f, 0.0f, 0.0f}));
    std::string pair = writeMesh(two, "two_cubes.obj");
    std::string cube = writeMesh(geometry::makeBox({1.0f, 1.0f, 1.0f}, 1), "one_cube.obj");
    std::string out = testing::TempDir() + "cut-stale";
    std::filesystem::remove_all(out);
    std::filesystem::create_directories(out);
    // Files of the user's: a piece_N.obj that is not a Kage piece, and another name.
    std::ofstream(out + "/piece_7.obj") << "# my own file\nv 0 0 0\n";
    std::ofstream(out + "/notes.txt") << "keep me\n";

    test::RunResult four = test::runKage("cut " + pair + " --plane 0,0.1,0,0,1,0 --out " + out);
    ASSERT_EQ(four.exitCode, 0) << four.err;
    ASSERT_TRUE(std::filesystem::exists(out + "/piece_3.obj"));
    test::RunResult second =
        test::runKage("cut " + cube + " --plane 0,0.1,0,0,1,0 --out " + out + " --report json");
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_EQ(filesIn(out),
              (std::vector<std::string>{"notes.txt", "piece_0.obj", "piece_1.obj", "piece_7.obj"}));
    EXPECT_EQ(test::slurp(out + "/piece_7.obj"), "# my own file\nv 0 0 0\n");
    double sum = 0;
    for (int i = 0; i < 2; ++i) {
        core::Diagnostics d;
        auto piece = geometry::importMesh(out + "/piece_" + std::to_string(i) + ".obj", d);
        ASSERT_TRUE(piece) << d.toString();
        sum += geometry::signedVolume(*piece);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << "the pieces in the folder are one cube's";
}

TEST(CutCommand, UvRegionAndPlaneNormalMustBeFinite) {
    std::string cube = writeMesh(geometry::makeBox({1.0f, 1.0f, 1.0f}, 1), "uv_cube.obj");
    std::string out = testing::TempDir() + "cut-finite";
    std::filesystem::remove_all(out);
    const std::string cut = "cut " + cube + " --out " + out + " --plane 0,0.1,0,0,1,0";
    for (const char* bad : {"0,0,1e308,1", "-1e39,0,1,1", "1e-50,0,2e-50,1", "0,0,0.5,nan",
                            "0.5,0,0.25,1", "0,0,inf,1"}) {
        test::RunResult r = test::runKage(cut + " --uv-region " + bad);
        EXPECT_EQ(r.exitCode, 2) << "--uv-region " << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--uv-region"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out + "/piece_0.obj"));
    EXPECT_EQ(test::runKage(cut + " --uv-region 0.5,0.5,0.75,1").exitCode, 0);

    const std::string base = "cut " + cube + " --out " + out + " --plane ";
    for (const char* bad : {"0,0,0,1e308,1e308,0", "0,0,0,-1e200,0,1e200", "0,0,0,nan,1,0",
                            "0,0,0,0,inf,0", "0,0,0,1e-200,1e-200,0"}) {
        test::RunResult r = test::runKage(base + bad);
        EXPECT_EQ(r.exitCode, 2) << "--plane " << bad << ": " << r.err;
    }
    EXPECT_EQ(test::runKage(base + "0,0.1,0,1e150,1e150,0").exitCode, 0);
}

TEST(CutCommand, TheReportMatchesTheWrittenPieces) {
    // A cube in a cube, both facing outward; and two overlapping spheres (self-intersecting).
    geometry::Mesh nested = geometry::makeBox({2.0f, 2.0f, 2.0f}, 1);
    nested.append(geometry::makeBox({1.0f, 1.0f, 1.0f}, 1));
    geometry::Mesh overlapping = geometry::makeSphere(0.5f, 24, 16);
    overlapping.append(moved(geometry::makeSphere(0.5f, 24, 16), {0.5f, 0.0f, 0.0f}));
    struct Case {
        std::string name;
        geometry::Mesh mesh;
        bool warns;
    };
    for (const Case& c :
         {Case{"nested_cubes", nested, false}, Case{"overlapping_spheres", overlapping, true}}) {
        std::string mesh = writeMesh(c.mesh, c.name + ".obj");
        std::string out = testing::TempDir() + "cut-report-" + c.name;
        std::filesystem::remove_all(out);
        test::RunResult r = test::runKage("cut " + mesh + " --plane 0,0.1,0,0.1,1,0.05 --out " +
                                          out + " --report json");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(r.err.find(": warning: ") != std::string::npos, c.warns) << r.err;
        EXPECT_EQ(r.out.find("\"warnings\":[]") == std::string::npos, c.warns) << r.out;
        std::vector<bool> closed = closedFlags(r.out);
        std::vector<double> volumes = numbersAfter(r.out, "volume");
        ASSERT_EQ(closed.size(), 2u) << r.out;
        for (std::size_t i = 0; i < closed.size(); ++i) {
            core::Diagnostics d;
            auto piece = geometry::importMesh(out + "/piece_" + std::to_string(i) + ".obj", d);
            ASSERT_TRUE(piece) << d.toString();
            const geometry::Topology& t = piece->topology();
            EXPECT_EQ(closed[i], t.isClosed() && t.isConsistentlyOriented()) << c.name << " " << i;
            if (closed[i]) {
                EXPECT_NEAR(volumes[i], geometry::signedVolume(*piece), 1e-6) << c.name << " " << i;
            }
        }
    }
}
