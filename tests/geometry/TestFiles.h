#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace kage::geometry::test {

inline std::filesystem::path referenceMeshes() {
    return std::filesystem::path(KAGE_SOURCE_DIR) / "packages/Reference/meshes";
}

inline std::filesystem::path scratchDir() {
    std::filesystem::path dir = std::filesystem::path(KAGE_BINARY_DIR) / "test-scratch/geometry";
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::filesystem::path writeScratch(const std::string& name, const std::string& contents) {
    std::filesystem::path path = scratchDir() / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path;
}

} // namespace kage::geometry::test
