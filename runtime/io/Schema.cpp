#include "runtime/io/Schema.h"

#include "runtime/io/Xml.h"

#include <libxml/parser.h>
#include <libxml/xmlreader.h>
#include <libxml/xmlschemas.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>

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

/**
 * Turns libxml2's schema errors into located diagnostics. A flood stays cheap and readable:
 * lines are found through an index built once (not by scanning from the top per error), errors
 * of one kind on one element are summarised after kPerElement, a file's after kPerFile, and
 * validation stops once kStop errors were raised (each costs libxml2 microseconds, and a 10 MB
 * file of unknown attributes raises a million).
 */
struct ErrorCollector {
    static constexpr int kPerElement = 3;
    static constexpr int kPerFile = 100;
    static constexpr int kStop = 2000;

    const std::string* path;
    core::Diagnostics* diagnostics;
    std::string_view text = {};
    std::vector<std::size_t> lineStarts = {};
    std::map<std::pair<const void*, int>, int> perElement = {}; // (node, error code) → count
    int shown = 0;
    int suppressedForFile = 0;
    int raised = 0;
    bool stopped = false;
    struct Summary {
        core::SourceLocation where;
        std::string element;
        int more = 0;
    };
    std::map<std::pair<const void*, int>, Summary> summaries = {};

    std::string_view lineOf(int line) {
        if (lineStarts.empty()) {
            lineStarts.push_back(0);
            for (std::size_t i = 0; i < text.size(); ++i)
                if (text[i] == '\n') lineStarts.push_back(i + 1);
        }
        if (line < 1 || std::size_t(line) > lineStarts.size()) return {};
        std::size_t start = lineStarts[std::size_t(line) - 1];
        std::size_t end =
            std::size_t(line) < lineStarts.size() ? lineStarts[std::size_t(line)] - 1 : text.size();
        return text.substr(start, end - start);
    }

    /** Adds the summaries of what was held back; called once after validation. */
    void finish() {
        for (const auto& [key, summary] : summaries)
            if (summary.more > 0)
                diagnostics->note(summary.where, "… and " + std::to_string(summary.more) +
                                                     " more errors of the same kind on element `" +
                                                     summary.element + "`");
        if (suppressedForFile > 0)
            diagnostics->note({*path, 1, 1}, "… and " + std::to_string(suppressedForFile) +
                                                 " more schema errors in this file (the first " +
                                                 std::to_string(kPerFile) + " are shown)");
        if (stopped)
            diagnostics->note({*path, 1, 1}, "schema validation stopped after " +
                                                 std::to_string(kStop) + " errors");
    }
};

std::string quoted(const std::string& message, const std::string& word) {
    std::size_t at = message.find(word + " '");
    if (at == std::string::npos) return {};
    std::size_t start = at + word.size() + 2;
    std::size_t end = message.find('\'', start);
    return end == std::string::npos ? std::string() : message.substr(start, end - start);
}

/** libxml2 gives no column for schema errors: find the attribute or element on its line. */
int findColumn(std::string_view source, const std::string& message) {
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
    ++collector->raised;
    // Streaming validation reports no node: an element is told apart by its line.
    std::pair<const void*, int> key{
        error->node ? error->node
                    : reinterpret_cast<const void*>(static_cast<std::uintptr_t>(error->line)),
        error->code};
    int seen = ++collector->perElement[key];
    if (seen > ErrorCollector::kPerElement) {
        auto summary = collector->summaries.find(key);
        if (summary != collector->summaries.end())
            ++summary->second.more;
        else
            ++collector->suppressedForFile; // none of this element's errors was shown
        return;
    }
    if (collector->shown >= ErrorCollector::kPerFile) {
        ++collector->suppressedForFile;
        return;
    }
    // libxml2 names elements "Element 'x': ..."; keep its words, they are precise.
    int column = error->int2 > 0
                     ? error->int2
                     : findColumn(collector->text.empty() ? std::string_view()
                                                          : collector->lineOf(error->line),
                                  message);
    core::SourceLocation where{*collector->path, error->line, column};
    collector->diagnostics->error(where, message);
    ++collector->shown;
    if (seen == ErrorCollector::kPerElement)
        collector->summaries[key] = {where, quoted(message, "Element"), 0};
}

void ignoreGenericError(void*, const char*, ...) {}

/** Well-formedness was checked (and located) by the tinyxml2 pass before validation. */
void ignoreReaderError(void*, xmlErrorPtr) {}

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
    // Validated while it streams through a reader (no tree), so a flood of errors can stop it.
    // NONET: never fetch anything; no NOENT: entities are not expanded (and were refused before).
    xmlTextReaderPtr reader = xmlReaderForMemory(
        text.data(), int(text.size()), path.c_str(), nullptr,
        XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE);
    if (!reader) {
        diagnostics.error({path, 1, 1}, "the file is not well-formed XML");
        return false;
    }
    xmlTextReaderSetStructuredErrorHandler(reader, ignoreReaderError, nullptr);
    int before = diagnostics.errorCount();
    ErrorCollector collector{&path, &diagnostics, text};
    xmlSchemaValidCtxtPtr context = xmlSchemaNewValidCtxt(it->second->schema);
    xmlSchemaSetValidStructuredErrors(context, collectError, &collector);
    bool wellFormed = true;
    if (xmlTextReaderSchemaValidateCtxt(reader, context, 0) != 0) {
        diagnostics.error({path, 1, 1}, "the schema could not be applied");
        wellFormed = false;
    }
    int read = 0;
    while (wellFormed && (read = xmlTextReaderRead(reader)) == 1) {
        if (collector.raised >= ErrorCollector::kStop) {
            collector.stopped = true;
            break;
        }
    }
    if (read < 0) wellFormed = false;
    bool valid = wellFormed && !collector.stopped && xmlTextReaderIsValid(reader) == 1 &&
                 collector.raised == 0;
    xmlFreeTextReader(reader);
    xmlSchemaFreeValidCtxt(context);
    collector.finish();
    if (!wellFormed && diagnostics.errorCount() == before)
        diagnostics.error({path, 1, 1}, "the file is not well-formed XML");
    else if (!valid && diagnostics.errorCount() == before)
        diagnostics.error({path, 1, 1}, "the file does not match its schema");
    return valid;
}

std::string dataRoot() {
    if (const char* root = std::getenv("KAGE_ROOT"); root && *root) return root;
    return KAGE_SOURCE_DIR;
}

} // namespace kage::io
