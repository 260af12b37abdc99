#pragma once

#include "runtime/core/Error.h"
#include "runtime/io/Project.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/Template.h"

#include <optional>
#include <string>

namespace kage::scene {

/**
 * Loads what a project's files are checked against, without a scene: the project manifest, the
 * registries and the templates of every listed package. What `kage validate --project`, the
 * engine and the studio's document need; the caller says which compiled-in modules exist, so
 * this layer knows none of them (the engine passes engine::registerBuiltinModules).
 *
 * Order: the manifest (`project` is a .kproject or its folder; io::loadProject, with the
 * package manifests), `registerModules` (when not null), the modules the project lists (shared
 * libraries, see Module.h; a missing one is located at its <module>), then the templates of
 * every package, checked (including that each names only packages its own declares). Returns false
 * when the project itself is broken or any of it reported an error; `out`, `registries` and
 * `templates` then hold what was loaded so far. \code io::Project project; scene::Registries
 * registries; scene::TemplateLibrary templates(registries); core::Diagnostics diagnostics; bool ok
 * = scene::loadProjectContext("projects/SilenceOfNight", engine::registerBuiltinModules, project,
 * registries, templates, diagnostics); \endcode
 */
bool loadProjectContext(const std::string& project, ModuleRegisterFunction registerModules,
                        io::Project& out, Registries& registries, TemplateLibrary& templates,
                        core::Diagnostics& diagnostics);

/**
 * The one decision of whether a project's scene can be played, shared by `kage validate` (for
 * every .kproject it checks) and engine::Engine::loadProject, so that the two refuse the same
 * inputs with the same located messages. loadProjectContext, then the scene: `scenePath` (a
 * package path; empty means the project's start scene) read as a <scene> file (a file of any
 * other kind is refused at its root element) and checked by checkScene, with the package rules.
 * Stops at the first stage that reports an error. Returns the scene, its `path` the package
 * path, when nothing was refused.
 * \code
 * auto scene = scene::checkProject("projects/SilenceOfNight", "", engine::registerBuiltinModules,
 *                                  project, registries, templates, diagnostics);
 * \endcode
 */
std::optional<SceneDescription>
checkProject(const std::string& project, const std::string& scenePath,
             ModuleRegisterFunction registerModules, io::Project& out, Registries& registries,
             TemplateLibrary& templates, core::Diagnostics& diagnostics);

} // namespace kage::scene
