// `kage cut` end to end: files in, OBJ pieces and the JSON report out, exit codes.

#include "tests/cutting/CutCorpus.h"
#include "tests/e2e/Run.h"

#include "runtime/core/Error.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <filesystem>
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
    EXPECT_NE(nonManifold.err.find("nonmanifold.obj: error: non-manifold edge"), std::string::npos)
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
