#include "runtime/ai/TableSet.h"

#include "runtime/ai/Validation.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace kage::ai {

TableCatalog::TableCatalog(std::map<std::string, std::string> explicitFiles)
    : m_explicit(std::move(explicitFiles)) {}

const TableCatalog::Loaded& TableCatalog::loadCached(const std::string& path) {
    // One load per file however it is spelled ("a/b.ssmap", "./a/b.ssmap"), so a switch back to
    // the first table reaches the same compiled table.
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
    std::string key = ec ? path : canonical.string();
    auto it = m_loaded.find(key);
    if (it == m_loaded.end()) {
        auto loaded = std::make_unique<Loaded>();
        loaded->table = loadTableFile(path, loaded->diagnostics);
        it = m_loaded.emplace(key, std::move(loaded)).first;
    }
    return *it->second;
}

const SenseReactTable* TableCatalog::load(const std::string& path, core::Diagnostics& diagnostics) {
    const Loaded& loaded = loadCached(path);
    diagnostics.append(loaded.diagnostics);
    return loaded.table ? &*loaded.table : nullptr;
}

const SenseReactTable* TableCatalog::find(const std::string& name, const std::string& fromPath,
                                          std::string* whyNot) {
    auto fail = [&](std::string reason) -> const SenseReactTable* {
        if (whyNot) *whyNot = std::move(reason);
        return nullptr;
    };
    if (auto it = m_explicit.find(name); it != m_explicit.end()) {
        const Loaded& loaded = loadCached(it->second);
        if (!loaded.table) return fail(it->second + " does not load");
        return &*loaded.table;
    }
    std::string folder = fs::path(fromPath).parent_path().string();
    auto files = m_folderFiles.find(folder);
    if (files == m_folderFiles.end()) {
        std::vector<std::string> found;
        std::error_code ec;
        for (fs::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end;
             it.increment(ec)) {
            std::error_code typeError;
            if (it->path().extension() == ".ssmap" && it->is_regular_file(typeError))
                found.push_back(it->path().string());
        }
        std::sort(found.begin(), found.end());
        files = m_folderFiles.emplace(folder, std::move(found)).first;
    }
    // A file named after the table is the usual case; any file whose `name` says so also counts.
    std::string brokenCandidate;
    for (int pass = 0; pass < 2; ++pass) {
        for (const std::string& file : files->second) {
            bool stemMatches = tableNameFromPath(file) == name;
            if ((pass == 0) != stemMatches) continue;
            const Loaded& loaded = loadCached(file);
            if (!loaded.table) {
                if (stemMatches) brokenCandidate = file;
                continue;
            }
            if (loaded.table->name == name) return &*loaded.table;
        }
    }
    if (!brokenCandidate.empty()) return fail(brokenCandidate + " does not load");
    return fail("no .ssmap file in " + (folder.empty() ? std::string(".") : folder) +
                " has name=\"" + name + "\"");
}

std::optional<TableSet> TableSet::compile(const std::string& path, TableCatalog& catalog,
                                          const Library& library, core::Diagnostics& diagnostics) {
    const SenseReactTable* first = catalog.load(path, diagnostics);
    if (!first) return std::nullopt;

    // Every table reachable through switches, each validated once.
    std::vector<const SenseReactTable*> sources{first};
    std::vector<std::map<std::string, int>> switchTargets;
    bool ok = true;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const SenseReactTable& table = *sources[i];
        core::Diagnostics findings;
        validateTable(
            table, library,
            [&](const std::string& name, std::string* whyNot) {
                return catalog.find(name, table.path, whyNot);
            },
            findings);
        diagnostics.append(findings);
        if (findings.hasErrors()) ok = false;
        std::map<std::string, int> targets;
        for (const TableEntry& entry : table.entries) {
            if (!entry.isSwitch()) continue;
            const SenseReactTable* target = catalog.find(entry.switchTable, table.path);
            if (!target) continue;
            auto known = std::find(sources.begin(), sources.end(), target);
            targets[entry.state] = int(known - sources.begin());
            if (known == sources.end()) sources.push_back(target);
        }
        switchTargets.push_back(std::move(targets));
    }
    if (!ok) return std::nullopt;

    TableSet set;
    set.m_library = &library;
    const int stateCount = int(library.states().size());
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const SenseReactTable& source = *sources[i];
        CompiledTable table;
        table.name = source.name;
        table.path = source.path;
        for (const std::string& name : source.defaults)
            table.defaults.push_back(library.stateIndex(name));
        if (!table.defaults.empty()) table.startState = table.defaults.front();
        table.entries.assign(std::size_t(stateCount), PairRange{});
        for (const TableEntry& entry : source.entries) {
            if (entry.isSwitch()) continue;
            PairRange range;
            range.begin = std::uint32_t(table.pairs.size());
            for (const SenseReactPair& pair : entry.pairs) {
                CompiledPair compiled;
                std::string_view sense = pair.sense;
                if (sense.substr(0, kNegationPrefix.size()) == kNegationPrefix) {
                    compiled.negate = 1;
                    sense.remove_prefix(kNegationPrefix.size());
                }
                compiled.senseSlot =
                    std::uint16_t(sense == kSenseDefault ? 0 : library.senseIndex(sense) + 1);
                if (pair.react == kDoNothing) {
                    compiled.kind = ReactKind::DoNothing;
                } else if (pair.react == kStatePrevious) {
                    compiled.kind = ReactKind::Previous;
                } else if (pair.react == kStateDefault) {
                    compiled.kind = ReactKind::Default;
                } else if (auto target = switchTargets[i].find(pair.react);
                           target != switchTargets[i].end()) {
                    compiled.kind = ReactKind::Switch;
                    compiled.target = target->second;
                } else {
                    compiled.kind = ReactKind::State;
                    compiled.target = library.stateIndex(pair.react);
                }
                table.pairs.push_back(compiled);
            }
            range.end = std::uint32_t(table.pairs.size());
            if (entry.state == kStateGlobal)
                table.global = range;
            else
                table.entries[std::size_t(library.stateIndex(entry.state))] = range;
        }
        set.m_tables.push_back(std::move(table));
    }
    return set;
}

int TableSet::findTable(std::string_view name) const {
    for (std::size_t i = 0; i < m_tables.size(); ++i)
        if (m_tables[i].name == name) return int(i);
    return -1;
}

std::string TableSet::senseText(const CompiledPair& pair) const {
    std::string base = pair.senseSlot == 0 ? std::string(kSenseDefault)
                                           : m_library->sense(pair.senseSlot - 1).name;
    return pair.negate ? std::string(kNegationPrefix) + base : base;
}

int TableSet::senseSlot(std::string_view senseName) const {
    if (senseName == kSenseDefault) return 0;
    int index = m_library->senseIndex(senseName);
    return index < 0 ? -1 : index + 1;
}

} // namespace kage::ai
