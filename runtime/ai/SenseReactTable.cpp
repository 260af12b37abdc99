#include "runtime/ai/SenseReactTable.h"

#include "runtime/core/Text.h"
#include "runtime/io/File.h"
#include "runtime/io/Schema.h"
#include "runtime/io/Xml.h"

namespace kage::ai {

namespace {

using core::didYouMean;

/** Reports attributes an element of the format does not have, with the closest one it does. */
bool checkAttributes(const io::XmlDocument& document, const io::XmlElement& element,
                     const std::vector<std::string>& allowed, core::Diagnostics& diagnostics) {
    bool ok = true;
    for (const io::XmlAttribute& attribute : element.attributes) {
        bool known = false;
        for (const std::string& name : allowed)
            known = known || name == attribute.name;
        if (!known) {
            diagnostics.error(document.locate(attribute),
                              "<" + element.name + "> has no attribute `" + attribute.name + "`" +
                                  didYouMean(attribute.name, allowed));
            ok = false;
        }
    }
    return ok;
}

/** A required attribute, non-empty; reports at the element when it is missing. */
const io::XmlAttribute* requireAttribute(const io::XmlDocument& document,
                                         const io::XmlElement& element, std::string_view name,
                                         core::Diagnostics& diagnostics) {
    const io::XmlAttribute* attribute = element.attribute(name);
    if (!attribute) {
        diagnostics.error(document.locate(element),
                          "<" + element.name + "> needs a `" + std::string(name) + "` attribute");
        return nullptr;
    }
    if (core::trim(attribute->value).empty()) {
        diagnostics.error(document.locate(*attribute), "`" + std::string(name) + "` is empty");
        return nullptr;
    }
    return attribute;
}

} // namespace

std::optional<std::string> SenseReactTable::startState() const {
    if (defaults.empty()) return std::nullopt;
    return defaults.front();
}

const TableEntry* SenseReactTable::entry(std::string_view state) const {
    for (const TableEntry& e : entries)
        if (!e.isSwitch() && e.state == state) return &e;
    return nullptr;
}

const TableEntry* SenseReactTable::switchEntry(std::string_view state) const {
    for (const TableEntry& e : entries)
        if (e.isSwitch() && e.state == state) return &e;
    return nullptr;
}

std::string tableNameFromPath(std::string_view path) {
    std::size_t slash = path.find_last_of("/\\");
    std::string_view file = slash == std::string_view::npos ? path : path.substr(slash + 1);
    std::size_t dot = file.find('.');
    return std::string(dot == std::string_view::npos ? file : file.substr(0, dot));
}

std::optional<SenseReactTable> readTable(const io::XmlDocument& document,
                                         core::Diagnostics& diagnostics) {
    const int errorsBefore = diagnostics.errorCount();
    const io::XmlElement& root = document.root;
    SenseReactTable table;
    table.path = document.path;
    table.where = document.locate(root);
    if (root.name != "SSMap") {
        diagnostics.error(document.locate(root), "expected an <SSMap> file, found <" + root.name +
                                                     ">" + didYouMean(root.name, {"SSMap"}));
        return std::nullopt;
    }
    checkAttributes(document, root, {"name", "defaults", "doc"}, diagnostics);
    table.name = root.get("name").value_or(tableNameFromPath(document.path));
    table.doc = root.get("doc", "");
    if (const io::XmlAttribute* defaults = root.attribute("defaults")) {
        table.defaultsWhere = document.locate(*defaults);
        for (std::string_view token : core::splitTokens(defaults->value))
            table.defaults.emplace_back(token);
        if (table.defaults.empty())
            diagnostics.error(table.defaultsWhere, "`defaults` names no state");
    }
    if (!root.text.empty())
        diagnostics.error(document.locate(root), "<SSMap> holds <state> elements, not text");

    for (const io::XmlElement& stateElement : root.children) {
        if (stateElement.isComment) continue;
        if (stateElement.name != "state") {
            diagnostics.error(document.locate(stateElement),
                              "<SSMap> holds <state> elements, not <" + stateElement.name + ">" +
                                  didYouMean(stateElement.name, {"state"}));
            continue;
        }
        checkAttributes(document, stateElement, {"name", "table", "doc"}, diagnostics);
        TableEntry entry;
        entry.where = document.locate(stateElement);
        if (const io::XmlAttribute* name =
                requireAttribute(document, stateElement, "name", diagnostics))
            entry.state = std::string(core::trim(name->value));
        if (const io::XmlAttribute* target = stateElement.attribute("table")) {
            entry.switchWhere = document.locate(*target);
            entry.switchTable = std::string(core::trim(target->value));
            if (entry.switchTable.empty()) diagnostics.error(entry.switchWhere, "`table` is empty");
        }
        entry.doc = stateElement.get("doc", "");
        if (!stateElement.text.empty())
            diagnostics.error(entry.where, "<state> holds <pair> elements, not text");
        for (const io::XmlElement& pairElement : stateElement.children) {
            if (pairElement.isComment) continue;
            if (pairElement.name != "pair") {
                diagnostics.error(document.locate(pairElement),
                                  "<state> holds <pair> elements, not <" + pairElement.name + ">" +
                                      didYouMean(pairElement.name, {"pair"}));
                continue;
            }
            checkAttributes(document, pairElement, {"sense", "react", "doc"}, diagnostics);
            SenseReactPair pair;
            pair.where = document.locate(pairElement);
            pair.doc = pairElement.get("doc", "");
            if (const io::XmlAttribute* sense =
                    requireAttribute(document, pairElement, "sense", diagnostics)) {
                pair.sense = std::string(core::trim(sense->value));
                pair.senseWhere = document.locate(*sense);
            }
            if (const io::XmlAttribute* react =
                    requireAttribute(document, pairElement, "react", diagnostics)) {
                pair.react = std::string(core::trim(react->value));
                pair.reactWhere = document.locate(*react);
            }
            if (!pairElement.children.empty() || !pairElement.text.empty())
                diagnostics.error(pair.where, "<pair> is empty: it has only `sense` and `react`");
            entry.pairs.push_back(std::move(pair));
        }
        if (entry.isSwitch() && !entry.pairs.empty())
            diagnostics.error(entry.pairs.front().where,
                              "`" + entry.state + "` is a table switch (to `" + entry.switchTable +
                                  "`): the pairs that run there belong in that table");
        table.entries.push_back(std::move(entry));
    }
    if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
    return table;
}

std::optional<SenseReactTable> loadTableText(std::string_view text, const std::string& path,
                                             core::Diagnostics& diagnostics) {
    auto document = io::parseXml(text, path, diagnostics);
    if (!document) return std::nullopt;
    // Our own reading first: its messages name the fix (did-you-mean); the schema then
    // enforces what is left (name syntax), so a file that loads here also passes xmllint.
    auto table = readTable(*document, diagnostics);
    if (!table) return std::nullopt;
    if (!io::SchemaSet::shared().validate(text, path, "SSMap", diagnostics)) return std::nullopt;
    return table;
}

std::optional<SenseReactTable> loadTableFile(const std::string& path,
                                             core::Diagnostics& diagnostics) {
    auto text = io::readTextFile(path, io::XmlLimits{}.maxBytes, diagnostics);
    if (!text) return std::nullopt;
    return loadTableText(*text, path, diagnostics);
}

} // namespace kage::ai
