#pragma once

#include "runtime/core/Error.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {

/**
 * The one place Kage reads and writes whole files. Every loader (XML, SSMap, sense traces,
 * materials, shaders, images, meshes) reads through readTextFile with its own size cap, and
 * every writer replaces files through writeFileAtomically, so a crash or a full disk never
 * leaves half a file behind.
 *
 * "Text" is the file's bytes in a std::string: nothing is decoded and line endings are kept, so
 * binary files (PNG, GLB) read the same way.
 *
 * \code
 * core::Diagnostics diagnostics;
 * if (auto text = io::readTextFile(path, 16u << 20, diagnostics)) use(*text);
 * else std::cerr << diagnostics.toString(); // "path: error: the file is too large (...)"
 *
 * std::string error;
 * if (!io::writeFileAtomically(path, canonical, &error)) std::cerr << path << ": " << error;
 * \endcode
 */

/**
 * Reads the whole file at `path`, refusing files over `maxBytes` (a regular file's size is
 * checked before reading it; pipes and /proc files, which report no size, are refused as soon
 * as they pass the cap). Returns nullopt when the path is a directory, cannot be opened, is over
 * the cap or fails to read, with the reason in `error`. The reason does not repeat the path:
 * the caller says which file, usually as the location of a diagnostic.
 */
std::optional<std::string> readTextFile(const std::string& path, std::size_t maxBytes,
                                        std::string* error = nullptr);

/**
 * readTextFile that reports a failure into `diagnostics` as an error at `where`, or at the file
 * itself (`path: error: reason`) when `where` names no file.
 */
std::optional<std::string> readTextFile(const std::string& path, std::size_t maxBytes,
                                        core::Diagnostics& diagnostics,
                                        const core::SourceLocation& where = {});

/**
 * Replaces a file atomically: writes a temporary file beside it (same folder, so the rename
 * cannot cross file systems), flushes and fsyncs it, keeps the old file's permissions, renames
 * it over the target and fsyncs the folder. Returns false with `error` on failure, leaving the
 * old file untouched and no temporary file behind.
 *
 * A symbolic link is followed (to its last target, even a dangling one): the file it points to
 * is replaced, with its temporary file in the target's folder, and the link stays a link.
 *
 * The temporary file is `.NAME.kage-tmp-PID-XXXXXX` (PID the writer's process id, XXXXXX
 * random) and the writer holds an exclusive flock on it while writing, so a run that is killed
 * half-way leaves a file that removeStaleTemporaryFiles can tell from one still being written.
 */
bool writeFileAtomically(const std::string& path, std::string_view content,
                         std::string* error = nullptr);

/**
 * The file a write to `path` replaces: `path` itself, or the last target of the symbolic links
 * it names (relative targets taken from each link's folder). Nullopt, with the reason in
 * `error`, for a loop of links.
 */
std::optional<std::string> resolveLinks(const std::string& path, std::string* error = nullptr);

/**
 * Removes the temporary files that writeFileAtomically left in `folder` when its process was
 * killed, and returns how many went (their names in `removed` when given). A file is removed
 * only when its writer is certainly gone: the process id in its name does not exist
 * (kill(pid, 0) fails with ESRCH) *and* nobody holds its flock. A file of a live process (another
 * `kage format`, the studio's autosave, this process's own threads) is never touched, nor is a
 * file of a process that merely shares the id (kept until that process ends), nor a name without
 * a process id (written before ids were recorded: its writer cannot be known). Links, folders and
 * any other names are left alone. Never throws; a folder that cannot be read removes nothing.
 *
 * \code
 * io::removeStaleTemporaryFiles("packages/Reference/scenes"); // before writing there
 * \endcode
 */
std::size_t removeStaleTemporaryFiles(const std::string& folder,
                                      std::vector<std::string>* removed = nullptr);

} // namespace kage::io
