#pragma once

// A small game written into a temporary folder for the input tests: package Common (a Dummy
// template with a Transform and Health), package Game (a scene with one Dummy, an input map) and
// projects/Game/Game.kproject naming that map in its `inputMap` setting.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

namespace kage::test {

inline const std::string kXmlHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

/** The test map: line numbers matter to the tests that locate its commands. */
inline std::string testInputMap() {
    return kXmlHeader +                 // line 1
           "<inputmap name=\"Test\">\n" // 2
           "    <action name=\"MoveForward\"><key name=\"W\"/><key name=\"Up\"/></action>\n" // 3
           "    <action name=\"Strafe\"><key name=\"D\"/><key name=\"A\" value=\"-1\"/></action>\n"
           "    <action name=\"Sneak\"><key name=\"LeftControl\"/></action>\n" // 5
           "    <action name=\"Hurt\" command=\"Dummy.Health.TakeDamage 10\"><key name=\"H\"/>"
           "<mouse button=\"left\"/></action>\n" // 6
           "    <action name=\"Fail\" command=\"Nobody.Health.TakeDamage 1\"><key name=\"F\"/>"
           "</action>\n"                                                               // 7
           "    <action name=\"Nudge\" command=\"Dummy.Transform.position 1 2 3\"/>\n" // 8
           "    <look mouse=\"true\" sensitivity=\"0.5\"/>\n"                          // 9
           "</inputmap>\n";
}

using Tree = std::map<std::string, std::string>; // relative path → content ("" removes)

inline Tree inputTestTree() {
    Tree tree;
    tree["packages/Common/package.kpackage"] =
        kXmlHeader + "<package name=\"Common\" version=\"1\"/>\n";
    tree["packages/Common/templates/Dummy.ktemplate"] =
        kXmlHeader + "<template name=\"Dummy\">\n"
                     "    <component name=\"Transform\" type=\"Transform\"/>\n"
                     "    <component name=\"Health\" type=\"Health\"/>\n"
                     "</template>\n";
    tree["packages/Game/package.kpackage"] = kXmlHeader + "<package name=\"Game\" version=\"1\">\n"
                                                          "    <dependency name=\"Common\"/>\n"
                                                          "</package>\n";
    tree["packages/Game/scenes/Level.kscene"] =
        kXmlHeader + "<scene name=\"Level\">\n"
                     "    <entities>\n"
                     "        <entity name=\"Dummy\" template=\"Common/Dummy\"/>\n"
                     "    </entities>\n"
                     "</scene>\n";
    tree["packages/Game/input/test.kinputmap"] = testInputMap();
    tree["projects/Game/Game.kproject"] =
        kXmlHeader + "<project name=\"Game\" startScene=\"Game/scenes/Level.kscene\">\n"
                     "    <package name=\"Common\"/>\n"
                     "    <package name=\"Game\"/>\n"
                     "    <setting name=\"inputMap\" value=\"Game/input/test.kinputmap\"/>\n"
                     "</project>\n";
    return tree;
}

/** Writes `tree` with `changes` applied under a fresh temporary folder; returns that folder. */
inline std::filesystem::path writeTree(const std::string& name, Tree tree,
                                       const Tree& changes = {}) {
    namespace fs = std::filesystem;
    for (const auto& [path, content] : changes) {
        if (content.empty())
            tree.erase(path);
        else
            tree[path] = content;
    }
    fs::path root =
        fs::path(testing::TempDir()) / ("kage-input-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(root);
    for (const auto& [path, content] : tree) {
        fs::create_directories((root / path).parent_path());
        std::ofstream(root / path, std::ios::binary) << content;
    }
    return fs::canonical(root);
}

inline void writeFile(const std::filesystem::path& file, const std::string& content) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << content;
}

} // namespace kage::test
