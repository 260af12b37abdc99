#pragma once

#include "runtime/io/Xml.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {

/**
 * Reads a Kage data file the one way every loader does: size cap, well-formedness, the root
 * element (which says the file's kind), then its XSD. With an empty `expectedRoot` any root
 * with a schema is accepted. Returns nullopt when anything is wrong; the reasons, located, are
 * in `diagnostics`.
 */
std::optional<XmlDocument> loadKageFile(const std::string& path, std::string_view expectedRoot,
                                        core::Diagnostics& diagnostics);
std::optional<XmlDocument> loadKageText(std::string_view text, const std::string& path,
                                        std::string_view expectedRoot,
                                        core::Diagnostics& diagnostics);

/** The extensions of Kage's XML file kinds: .kproject .kpackage .kscene .ktemplate .ssmap
 * .kmaterial .kinputmap .kinput. */
const std::vector<std::string>& kageFileExtensions();
bool isKageFile(const std::string& path);

/** The file extension for files with this root element (".kscene" for <scene>), or "". */
std::string extensionForRoot(std::string_view rootElement);

} // namespace kage::io
