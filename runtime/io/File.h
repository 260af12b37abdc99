#pragma once

#include "runtime/core/Error.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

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
 */
bool writeFileAtomically(const std::string& path, std::string_view content,
                         std::string* error = nullptr);

} // namespace kage::io
