#pragma once

#include "runtime/core/Error.h"
#include "runtime/io/Project.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Template.h"

#include <string>

namespace kage::scene {

/**
 * Loads what a project's files are checked against, without a scene: the project manifest, the
 * registries and the templates of every listed package. What `kage validate --project`, the
 * engine and the studio's document need; the caller says which compiled-in modules exist, so
 * this layer knows none of them (the engine passes engine::registerBuiltinModules).
 *
 * Order: the manifest (`project` is a .kproject or its folder), `registerModules` (when not
 * null), the modules the project lists (shared libraries, see Module.h), then the templates of
 * every package, checked. Returns false when the project itself is broken or any of it reported
 * an error; `out`, `registries` and `templates` then hold what was loaded so far.
 * \code
 * io::Project project;
 * scene::Registries registries;
 * scene::TemplateLibrary templates(registries);
 * core::Diagnostics diagnostics;
 * bool ok = scene::loadProjectContext("projects/SilenceOfNight", engine::registerBuiltinModules,
 *                                     project, registries, templates, diagnostics);
 * \endcode
 */
bool loadProjectContext(const std::string& project, ModuleRegisterFunction registerModules,
                        io::Project& out, Registries& registries, TemplateLibrary& templates,
                        core::Diagnostics& diagnostics);

} // namespace kage::scene
