#include "runtime/io/PackageFileSystem.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace kage;
namespace fs = std::filesystem;

namespace {

io::PackageFileSystem treeFiles() {
    io::PackageFileSystem files;
    files.addRoot(std::string(KAGE_SOURCE_DIR) + "/packages");
    return files;
}

} // namespace

TEST(PackageFileSystem, ResolvesPackagePaths) {
    io::PackageFileSystem files = treeFiles();
    EXPECT_TRUE(files.exists("Base/templates/SimpleObject.ktemplate"));
    EXPECT_FALSE(files.exists("Base/templates/Nothing.ktemplate"));
    auto path = files.tryResolve("Base/meshes/unit_box.obj");
    ASSERT_TRUE(path);
    EXPECT_EQ(files.packagePathOf(*path).value(), "Base/meshes/unit_box.obj");
    auto packages = files.packages();
    EXPECT_NE(std::find(packages.begin(), packages.end(), "SilenceOfNight"), packages.end());
    auto templates = files.list("Base/templates", {".ktemplate"});
    EXPECT_NE(std::find(templates.begin(), templates.end(), "Base/templates/Light.ktemplate"),
              templates.end());
}

TEST(PackageFileSystem, NothingEscapesItsPackage) {
    io::PackageFileSystem files = treeFiles();
    std::string error;
    for (const char* bad : {"/etc/passwd", "Base/../../etc/passwd", "Base/./x", "Base\\x", "",
                            "Base//x", "C:/x", "Base/templates/../../SilenceOfNight/x"}) {
        EXPECT_FALSE(files.tryResolve(bad, &error)) << bad;
        EXPECT_FALSE(error.empty()) << bad;
    }
    EXPECT_FALSE(files.tryResolve("Bsae/templates/Light.ktemplate", &error));
    EXPECT_NE(error.find("did you mean `Base`"), std::string::npos);
    EXPECT_THROW(files.resolve("../x", {"s.kscene", 3, 4}), core::Error);
}

TEST(PackageFileSystem, SymbolicLinksOutOfAPackageAreRefused) {
    fs::path root = fs::path(testing::TempDir()) / "kage-pfs";
    fs::remove_all(root);
    fs::create_directories(root / "Pack");
    fs::create_symlink("/etc", root / "Pack" / "escape");
    io::PackageFileSystem files;
    files.addRoot(root.string());
    std::string error;
    EXPECT_FALSE(files.tryResolve("Pack/escape/passwd", &error));
    EXPECT_NE(error.find("outside package"), std::string::npos);
    fs::remove_all(root);
}
