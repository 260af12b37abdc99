#include "runtime/io/Schema.h"

#include "runtime/io/Xml.h"

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#ifndef KAGE_SOURCE_DIR
#define KAGE_SOURCE_DIR "."
#endif

namespace kage::io {

namespace fs = std::filesystem;

struct SchemaSet::Compiled {
    std::string file;
    xmlSchemaPtr schema = nullptr;
    ~Compiled() {
        if (schema) xmlSchemaFree(schema);
    }
};

namespace {

struct ErrorCollector {
    const std::string* path;
    core::Diagnostics* diagnostics;
    std::string_view text = {};
};

std::string_view lineOf(std::string_view text, int line) {
    std::size_t start = 0;
    for (int l = 1; l < line; ++l) {
        start = text.find('\n', start);
        if (start == std::string_view::npos) return {};
        ++start;
    }
    std::size_t end = text.find('\n', start);
    return text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
}

std::string quoted(const std::string& message, const std::string& word) {
    std::size_t at = message.find(word + " '");
    if (at == std::string::npos) return {};
    std::size_t start = at + word.size() + 2;
    std::size_t end = message.find('\'', start);
    return end == std::string::npos ? std::string() : message.substr(start, end - start);
}

/** libxml2 gives no column for schema errors: find the attribute or element on its line. */
int findColumn(std::string_view text, int line, const std::string& message) {
    std::string_view source = lineOf(text, line);
    if (source.empty()) return 1;
    std::string attribute = quoted(message, "attribute");
    if (!attribute.empty()) {
        std::size_t at = source.find(attribute + "=");
        if (at != std::string_view::npos) return int(at) + 1;
    }
    std::string element = quoted(message, "Element");
    if (!element.empty()) {
        std::size_t at = source.find("<" + element);
        if (at != std::string_view::npos) return int(at) + 1;
    }
    std::size_t first = source.find_first_not_of(" \t");
    return first == std::string_view::npos ? 1 : int(first) + 1;
}

void collectError(void* context, xmlErrorPtr error) {
    auto* collector = static_cast<ErrorCollector*>(context);
    if (!error || !collector->diagnostics) return;
    std::string message = error->message ? error->message : "schema violation";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    // libxml2 names elements "Element 'x': ..."; keep its words, they are precise.
    int column = error->int2 > 0 ? error->int2 : findColumn(collector->text, error->line, message);
    collector->diagnostics->error({*collector->path, error->line, column}, message);
}

void ignoreGenericError(void*, const char*, ...) {}

} // namespace

SchemaSet::SchemaSet(const std::string& directory, core::Diagnostics* diagnostics) {
    xmlInitParser();
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(directory, ec))
        if (entry.path().extension() == ".xsd") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        // The root elements a schema declares are its top-level xs:element names.
        core::Diagnostics local;
        auto document = readXmlFile(file.string(), local);
        if (!document) {
            if (diagnostics) diagnostics->append(local);
            continue;
        }
        std::string filePath = file.string();
        ErrorCollector collector{&filePath, diagnostics};
        xmlSchemaParserCtxtPtr parser = xmlSchemaNewParserCtxt(filePath.c_str());
        xmlSchemaSetParserStructuredErrors(parser, collectError, &collector);
        xmlSetGenericErrorFunc(nullptr, ignoreGenericError);
        auto compiled = std::make_shared<Compiled>();
        compiled->file = filePath;
        compiled->schema = xmlSchemaParse(parser);
        xmlSchemaFreeParserCtxt(parser);
        if (!compiled->schema) continue;
        for (const XmlElement* element : document->root.childrenNamed("xs:element")) {
            if (auto name = element->get("name")) m_byRoot[*name] = compiled;
        }
    }
}

SchemaSet::~SchemaSet() = default;

SchemaSet& SchemaSet::shared() {
    static SchemaSet schemas((fs::path(dataRoot()) / "schemas").string());
    return schemas;
}

bool SchemaSet::knows(std::string_view rootElement) const {
    return m_byRoot.find(rootElement) != m_byRoot.end();
}

std::vector<std::string> SchemaSet::rootElements() const {
    std::vector<std::string> names;
    for (const auto& [name, compiled] : m_byRoot)
        names.push_back(name);
    return names;
}

std::string SchemaSet::schemaFile(std::string_view rootElement) const {
    auto it = m_byRoot.find(rootElement);
    return it == m_byRoot.end() ? std::string() : it->second->file;
}

bool SchemaSet::validate(std::string_view text, const std::string& path,
                         std::string_view rootElement, core::Diagnostics& diagnostics) const {
    auto it = m_byRoot.find(rootElement);
    if (it == m_byRoot.end()) {
        diagnostics.error({path, 1, 1},
                          "no schema declares the root element <" + std::string(rootElement) + ">");
        return false;
    }
    xmlSetGenericErrorFunc(nullptr, ignoreGenericError);
    // NONET: never fetch anything; no NOENT: entities are not expanded (and were refused before).
    xmlDocPtr document =
        xmlReadMemory(text.data(), int(text.size()), path.c_str(), nullptr,
                      XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE);
    if (!document) {
        diagnostics.error({path, 1, 1}, "the file is not well-formed XML");
        return false;
    }
    int before = diagnostics.errorCount();
    ErrorCollector collector{&path, &diagnostics, text};
    xmlSchemaValidCtxtPtr context = xmlSchemaNewValidCtxt(it->second->schema);
    xmlSchemaSetValidStructuredErrors(context, collectError, &collector);
    int result = xmlSchemaValidateDoc(context, document);
    xmlSchemaFreeValidCtxt(context);
    xmlFreeDoc(document);
    if (result != 0 && diagnostics.errorCount() == before)
        diagnostics.error({path, 1, 1}, "the file does not match its schema");
    return result == 0;
}

std::string dataRoot() {
    if (const char* root = std::getenv("KAGE_ROOT"); root && *root) return root;
    return KAGE_SOURCE_DIR;
}

} // namespace kage::io
