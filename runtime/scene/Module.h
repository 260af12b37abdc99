#pragma once

#include "runtime/core/Error.h"

#include <string>
#include <vector>

namespace kage::scene {

class Registries;

/**
 * A module fills the registries (the thesis's 1.3.1). Modules compiled in are called by the
 * engine at start; a project may list extra modules, shared libraries loaded at start that
 * export the C function
 * \code
 * extern "C" void kageRegisterModule(kage::scene::Registries& registries);
 * \endcode
 * The library for module NAME is `libkage_module_NAME.so`, looked for in $KAGE_MODULE_PATH
 * (colon-separated) and in the `modules/` folder beside the executable's `bin/` folder.
 */
using ModuleRegisterFunction = void (*)(Registries&);

/** Registers a compiled-in module once (a second call with the same name does nothing). */
void registerModule(Registries& registries, const std::string& name,
                    ModuleRegisterFunction registerTypes);

/** Folders searched for module libraries. */
std::vector<std::string> moduleSearchPath();

/** Loads module NAME and lets it register; false (with a located reason) when it cannot. */
bool loadModule(Registries& registries, const std::string& name, core::Diagnostics& diagnostics,
                const core::SourceLocation& where = {});

/** Loads every module library in the search path (the context of `kage validate` without a
 * project). */
void loadAllModules(Registries& registries, core::Diagnostics& diagnostics);

} // namespace kage::scene
