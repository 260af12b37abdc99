#include "runtime/scene/Module.h"

#include "runtime/core/Text.h"
#include "runtime/scene/Registry.h"

#include <algorithm>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <unistd.h>

namespace kage::scene {

namespace fs = std::filesystem;

void registerModule(Registries& registries, const std::string& name,
                    ModuleRegisterFunction registerTypes) {
    if (std::find(registries.modules.begin(), registries.modules.end(), name) !=
        registries.modules.end())
        return;
    registries.modules.push_back(name);
    registerTypes(registries);
}

std::vector<std::string> moduleSearchPath() {
    std::vector<std::string> folders;
    if (const char* path = std::getenv("KAGE_MODULE_PATH"))
        for (std::string_view folder : core::splitTokens(path, ":"))
            folders.emplace_back(folder);
    std::error_code ec;
    fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        // bin/kage → modules/, and bin/bench/x or tests in the build folder → modules/ too.
        for (fs::path at = executable.parent_path(); !at.empty() && at != at.parent_path();
             at = at.parent_path()) {
            if (fs::is_directory(at / "modules", ec)) {
                folders.push_back((at / "modules").string());
                break;
            }
        }
    }
    return folders;
}

bool loadModule(Registries& registries, const std::string& name, core::Diagnostics& diagnostics,
                const core::SourceLocation& where) {
    if (std::find(registries.modules.begin(), registries.modules.end(), name) !=
        registries.modules.end())
        return true;
    bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
    if (!plain) {
        diagnostics.error(where,
                          "module name `" + name + "` may hold only letters, digits and `_`");
        return false;
    }
    std::string library = "libkage_module_" + name + ".so";
    for (const std::string& folder : moduleSearchPath()) {
        fs::path file = fs::path(folder) / library;
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) continue;
        void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            diagnostics.error(where, "module `" + name + "`: " + ::dlerror());
            return false;
        }
        auto entry =
            reinterpret_cast<ModuleRegisterFunction>(::dlsym(handle, "kageRegisterModule"));
        if (!entry) {
            diagnostics.error(where, "module `" + name + "` (" + file.string() +
                                         ") has no kageRegisterModule function");
            ::dlclose(handle);
            return false;
        }
        // The library stays loaded for the life of the process: its types are now registered.
        try {
            registerModule(registries, name, entry);
        } catch (const core::Error& e) {
            diagnostics.error(where, "module `" + name + "`: " + e.message());
            return false;
        }
        return true;
    }
    diagnostics.error(where, "module `" + name + "` not found (looked for " + library + " in " +
                                 std::to_string(moduleSearchPath().size()) +
                                 " folder(s); set KAGE_MODULE_PATH)");
    return false;
}

void loadAllModules(Registries& registries, core::Diagnostics& diagnostics) {
    const std::string prefix = "libkage_module_";
    for (const std::string& folder : moduleSearchPath()) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(folder, ec)) {
            std::string file = entry.path().filename().string();
            if (file.rfind(prefix, 0) != 0 || entry.path().extension() != ".so") continue;
            std::string name = file.substr(prefix.size(), file.size() - prefix.size() - 3);
            loadModule(registries, name, diagnostics, {entry.path().string(), 0, 0});
        }
    }
}

} // namespace kage::scene
