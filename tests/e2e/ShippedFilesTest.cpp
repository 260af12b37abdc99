// Every shipped scene and template goes through the data model and back to the same bytes:
// what the studio saves for an unchanged file is what is on disk.

#include "runtime/engine/Engine.h"
#include "runtime/io/File.h"
#include "runtime/io/KageFile.h"
#include "runtime/scene/Scene.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace kage;
namespace fs = std::filesystem;

TEST(ShippedFiles, RoundTripThroughTheDataModelByteForByte) {
    int checked = 0;
    for (const auto& entry :
         fs::recursive_directory_iterator(std::string(KAGE_SOURCE_DIR) + "/packages")) {
        std::string extension = entry.path().extension().string();
        if (extension != ".kscene" && extension != ".ktemplate" && extension != ".kproject" &&
            extension != ".kpackage")
            continue;
        std::string path = entry.path().string();
        std::string text = *io::readTextFile(path, 1 << 24);
        core::Diagnostics d;
        auto document = io::loadKageText(text, path, "", d);
        ASSERT_TRUE(document) << d.toString();
        EXPECT_EQ(io::writeXml(*document), text) << path << " is not canonical";
        if (extension == ".kscene") {
            auto s = scene::sceneFromXml(*document, d);
            ASSERT_TRUE(s) << d.toString();
            EXPECT_EQ(io::writeXml(scene::sceneToXml(*s)), text) << path;
        } else if (extension == ".ktemplate") {
            auto t = scene::templateFromXml(*document, "P", d);
            ASSERT_TRUE(t) << d.toString();
            EXPECT_EQ(io::writeXml(scene::templateToXml(*t)), text) << path;
        }
        ++checked;
    }
    EXPECT_GE(checked, 30);
}
