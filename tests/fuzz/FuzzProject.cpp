// Fuzz target: the project manifest loader (schema, packages, start scene, step rate).
// Invariant: no crash, and a refusal always carries a located reason.

#include "runtime/io/KageFile.h"
#include "runtime/io/Project.h"
#include "runtime/io/Schema.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // loadProject reads a file (it resolves packages beside it): write the input into the tree's
    // projects/ shape in a private temporary folder.
    static const std::string folder = [] {
        std::string dir = std::filesystem::temp_directory_path() /
                          ("kage-fuzz-project-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir + "/projects/P");
        std::filesystem::create_directory_symlink(kage::io::dataRoot() + "/packages",
                                                  dir + "/packages");
        return dir + "/projects/P";
    }();
    std::string file = folder + "/P.kproject";
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    kage::core::Diagnostics d;
    auto project = kage::io::loadProject(file, d);
    if (!project && !d.hasErrors()) std::abort();
    if (project) project->fileSystem().packages();
    return 0;
}
