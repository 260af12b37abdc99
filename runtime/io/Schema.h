#pragma once

#include "runtime/core/Error.h"

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {

/**
 * The XSDs in `schemas/`, indexed by the root element each declares. File kinds are told apart
 * by their root element, so validating a file means: read its root, pick that schema, validate
 * with libxml2. Schemas are enforced whenever Kage loads a file, not only in tests.
 * \code
 * auto& schemas = SchemaSet::shared();
 * schemas.validate(text, "Base/templates/Light.ktemplate", "template", diagnostics);
 * \endcode
 */
class SchemaSet {
public:
    /** Loads every *.xsd in `directory`. Problems with the schemas themselves go to `diagnostics`.
     */
    explicit SchemaSet(const std::string& directory, core::Diagnostics* diagnostics = nullptr);
    ~SchemaSet();
    SchemaSet(const SchemaSet&) = delete;
    SchemaSet& operator=(const SchemaSet&) = delete;

    /** The schemas of this source tree (dataRoot()/schemas), loaded once. */
    static SchemaSet& shared();

    bool knows(std::string_view rootElement) const;
    std::vector<std::string> rootElements() const;
    /** The .xsd file that declares this root, or "". */
    std::string schemaFile(std::string_view rootElement) const;

    /**
     * Validates `text` (already known to be well-formed and DTD-free) against the schema of
     * `rootElement`. Each violation is reported at its line and column. Returns true when valid.
     */
    bool validate(std::string_view text, const std::string& path, std::string_view rootElement,
                  core::Diagnostics& diagnostics) const;

private:
    struct Compiled;
    std::map<std::string, std::shared_ptr<Compiled>, std::less<>> m_byRoot;
};

/**
 * The folder holding `schemas/`, `packages/` and `projects/`: $KAGE_ROOT when set, else the
 * source tree the binary was built from.
 */
std::string dataRoot();

} // namespace kage::io
