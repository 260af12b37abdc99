#pragma once

#include "runtime/ai/Library.h"
#include "runtime/ai/SenseReactTable.h"
#include "runtime/core/Error.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kage::ai {

/**
 * Finds and loads tables by name, the way table switches are resolved: first the files given
 * explicitly (`kage fsm --table NAME=FILE`), then the .ssmap files in the folder of the table
 * that names the switch. Each file is loaded once; its findings are kept with it.
 */
class TableCatalog {
public:
    explicit TableCatalog(std::map<std::string, std::string> explicitFiles = {});

    /** Loads (once) the table in `path`; null when it does not load, with the reasons in
     * `diagnostics`. */
    const SenseReactTable* load(const std::string& path, core::Diagnostics& diagnostics);
    /**
     * The table called `name` as seen from the table file `fromPath`; null with a reason in
     * `whyNot` when there is none or it does not load.
     */
    const SenseReactTable* find(const std::string& name, const std::string& fromPath,
                                std::string* whyNot = nullptr);

private:
    struct Loaded {
        std::optional<SenseReactTable> table;
        core::Diagnostics diagnostics;
    };
    const Loaded& loadCached(const std::string& path);

    std::map<std::string, std::string> m_explicit;
    std::map<std::string, std::unique_ptr<Loaded>> m_loaded;
    std::map<std::string, std::vector<std::string>> m_folderFiles;
};

/** What a pair does when its sense is true, compiled. */
enum class ReactKind : std::uint8_t { State, Previous, Default, DoNothing, Switch };

/**
 * One sense-react pair compiled to integers. The sense is a slot in the per-tick sense values:
 * slot 0 is `Default` (always true), slot i + 1 is library sense i; `negate` is 1 for `not_X`.
 * The pair fires when `value[senseSlot] != negate`.
 */
struct CompiledPair {
    std::uint16_t senseSlot = 0;
    std::uint8_t negate = 0;
    ReactKind kind = ReactKind::DoNothing;
    std::int32_t target = -1; // library state index (State) or table index (Switch)
};

/** A contiguous run of pairs in CompiledTable::pairs: one entry. */
struct PairRange {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
};

/** One table compiled: every entry indexed by library state index, the StateGlobal entry apart. */
struct CompiledTable {
    std::string name;
    std::string path;
    int startState = -1; // first declared default, or -1
    std::vector<int> defaults;
    std::vector<CompiledPair> pairs;
    std::vector<PairRange> entries; // one per library state
    PairRange global;
};

/**
 * The tables one agent can run: its own table first (index 0) and every table reachable
 * from it through table switches. Compiling checks each table (validateTable) and refuses a
 * set with errors, so a compiled set never names an unknown sense, state or table.
 * \code
 * core::Diagnostics diagnostics;
 * TableCatalog catalog;
 * auto tables = TableSet::compile("Base/behaviours/Guard.ssmap", catalog, Library::builtin(),
 * diagnostics); \endcode
 */
class TableSet {
public:
    static std::optional<TableSet> compile(const std::string& path, TableCatalog& catalog,
                                           const Library& library, core::Diagnostics& diagnostics);

    const Library& library() const { return *m_library; }
    int tableCount() const { return int(m_tables.size()); }
    const CompiledTable& table(int index) const { return m_tables[std::size_t(index)]; }
    int findTable(std::string_view name) const;
    /** Number of sense slots (library senses + 1 for Default). */
    int senseSlotCount() const { return int(m_library->senses().size()) + 1; }
    /** The sense as written: "SenseSeePlayer", "not_SenseSeePlayer", "Default". */
    std::string senseText(const CompiledPair& pair) const;
    const std::string& stateName(int state) const { return m_library->state(state).name; }
    /** Slot of a sense name ("Default" is 0), or -1. */
    int senseSlot(std::string_view senseName) const;

private:
    const Library* m_library = nullptr;
    std::vector<CompiledTable> m_tables;
};

} // namespace kage::ai
