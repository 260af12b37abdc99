#include "runtime/io/KageFile.h"

#include "runtime/core/Text.h"
#include "runtime/io/File.h"
#include "runtime/io/Schema.h"

#include <filesystem>

namespace kage::io {

std::optional<XmlDocument> loadKageText(std::string_view text, const std::string& path,
                                        std::string_view expectedRoot,
                                        core::Diagnostics& diagnostics) {
    auto document = parseXml(text, path, diagnostics);
    if (!document) return std::nullopt;
    const SchemaSet& schemas = SchemaSet::shared();
    const std::string& root = document->root.name;
    if (!expectedRoot.empty() && root != expectedRoot) {
        diagnostics.error(document->locate(document->root), "expected a <" +
                                                                std::string(expectedRoot) +
                                                                "> file, found <" + root + ">");
        return std::nullopt;
    }
    if (!schemas.knows(root)) {
        diagnostics.error(document->locate(document->root),
                          "<" + root + "> is not a Kage file kind" +
                              core::didYouMean(root, schemas.rootElements()));
        return std::nullopt;
    }
    if (!schemas.validate(text, path, root, diagnostics)) return std::nullopt;
    return document;
}

std::optional<XmlDocument> loadKageFile(const std::string& path, std::string_view expectedRoot,
                                        core::Diagnostics& diagnostics) {
    auto text = readTextFile(path, XmlLimits{}.maxBytes, diagnostics, {path, 1, 1});
    if (!text) return std::nullopt;
    return loadKageText(*text, path, expectedRoot, diagnostics);
}

const std::vector<std::string>& kageFileExtensions() {
    static const std::vector<std::string> extensions = {".kproject",  ".kpackage", ".kscene",
                                                        ".ktemplate", ".ssmap",    ".kmaterial",
                                                        ".kinputmap", ".kinput"};
    return extensions;
}

bool isKageFile(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (const std::string& known : kageFileExtensions())
        if (extension == known) return true;
    return false;
}

std::string extensionForRoot(std::string_view rootElement) {
    if (rootElement == "project") return ".kproject";
    if (rootElement == "package") return ".kpackage";
    if (rootElement == "scene") return ".kscene";
    if (rootElement == "template") return ".ktemplate";
    if (rootElement == "SSMap") return ".ssmap";
    if (rootElement == "material") return ".kmaterial";
    if (rootElement == "inputmap") return ".kinputmap";
    if (rootElement == "input") return ".kinput";
    return "";
}

} // namespace kage::io
