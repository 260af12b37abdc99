#pragma once

// Internal to kage_geometry: file helpers shared by the readers and writers.

#include <cstddef>
#include <string>

namespace kage::geometry {

/** Largest mesh file the importers read (1 GiB); bigger inputs are refused, not attempted. */
constexpr std::size_t kMaxMeshFileBytes = std::size_t(1) << 30;

/** Reads a whole file into `out`; "" on success, else a message for a diagnostic. */
std::string readFileCapped(const std::string& path, std::string& out,
                           std::size_t maxBytes = kMaxMeshFileBytes);
/** Writes via a temporary file in the same folder, then renames; "" on success. */
std::string writeFileAtomically(const std::string& path, const std::string& contents);

} // namespace kage::geometry
