#include "runtime/ai/Validation.h"

#include "runtime/ai/TableSet.h"
#include "runtime/core/Text.h"

#include <map>
#include <set>

namespace kage::ai {

namespace {

bool isReaction(std::string_view name) {
    return name == kStatePrevious || name == kStateDefault || name == kDoNothing;
}

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names)
        text += (text.empty() ? "" : " ") + name;
    return text;
}

std::string located(const core::SourceLocation& where) {
    return where.toString();
}

/** The checks, with the table's name sets built once. */
class TableChecker {
public:
    TableChecker(const SenseReactTable& table, const Library& library, const TableLookup& lookup,
                 core::Diagnostics& diagnostics)
        : m_table(table), m_library(library), m_lookup(lookup), m_diagnostics(diagnostics) {}

    void run() {
        collectNames();
        checkEntries();
        checkDefaults();
        checkSwitches();
        analyseGraph();
    }

private:
    void collectNames() {
        for (const StateDesc& state : m_library.states())
            if (state.name != kStateGlobal) m_reactionCandidates.push_back(state.name);
        m_reactionCandidates.insert(
            m_reactionCandidates.end(),
            {std::string(kStatePrevious), std::string(kStateDefault), std::string(kDoNothing)});
        m_senseCandidates = m_library.senseNames();
        m_senseCandidates.push_back(std::string(kSenseDefault));
        for (const TableEntry& entry : m_table.entries)
            if (entry.isSwitch() && !entry.state.empty()) m_switches.emplace(entry.state, &entry);
        for (const auto& [name, entry] : m_switches)
            m_reactionCandidates.push_back(name);
    }

    void checkEntries() {
        std::map<std::string, const TableEntry*> seen;
        for (const TableEntry& entry : m_table.entries) {
            if (entry.state.empty()) continue;
            if (auto it = seen.find(entry.state); it != seen.end()) {
                m_diagnostics.error(entry.where, "duplicate entry `" + entry.state +
                                                     "` (first at " + located(it->second->where) +
                                                     ")");
                continue;
            }
            seen.emplace(entry.state, &entry);
            if (entry.isSwitch()) {
                if (m_library.stateIndex(entry.state) >= 0 || isReaction(entry.state) ||
                    entry.state == kSenseDefault)
                    m_diagnostics.error(entry.where, "the table switch `" + entry.state +
                                                         "` needs a name of its own: `" +
                                                         entry.state +
                                                         "` already means something else");
                continue;
            }
            if (isReaction(entry.state) || entry.state == kSenseDefault) {
                m_diagnostics.error(entry.where,
                                    "`" + entry.state +
                                        "` is a reaction, not a state: it cannot have an entry");
            } else if (m_library.stateIndex(entry.state) < 0) {
                std::vector<std::string> states = m_library.stateNames();
                m_diagnostics.error(entry.where, "unknown state `" + entry.state + "`" +
                                                     core::didYouMean(entry.state, states));
            }
            checkPairs(entry);
        }
    }

    /** Returns true when the sense is known. */
    bool checkSense(const SenseReactPair& pair) {
        std::string_view base = pair.sense;
        bool negated = false;
        if (base.substr(0, kNegationPrefix.size()) == kNegationPrefix) {
            base.remove_prefix(kNegationPrefix.size());
            negated = true;
        }
        if (base == kSenseDefault || m_library.senseIndex(base) >= 0) return true;
        std::string suggestion;
        if (auto match = core::closestMatch(base, m_senseCandidates))
            suggestion =
                " — did you mean `" + std::string(negated ? kNegationPrefix : "") + *match + "`?";
        else if (!negated) {
            // "notSenseSeePlayer", "not SenseSeePlayer": the prefix written another way.
            for (std::string_view prefix : {"not", "Not_", "NOT_", "!"})
                if (base.substr(0, prefix.size()) == prefix &&
                    m_library.senseIndex(base.substr(prefix.size())) >= 0)
                    suggestion =
                        " — did you mean `not_" + std::string(base.substr(prefix.size())) + "`?";
        }
        m_diagnostics.error(pair.senseWhere, "unknown sense `" + pair.sense + "`" + suggestion);
        return false;
    }

    void checkReact(const SenseReactPair& pair) {
        const std::string& react = pair.react;
        if (isReaction(react) || m_switches.count(react)) return;
        if (react == kStateGlobal) {
            m_diagnostics.error(pair.reactWhere,
                                "`StateGlobal` is walked every tick; an agent cannot go to it");
            return;
        }
        if (m_library.stateIndex(react) >= 0) return;
        m_diagnostics.error(pair.reactWhere, "unknown state `" + react + "`" +
                                                 core::didYouMean(react, m_reactionCandidates));
    }

    void checkPairs(const TableEntry& entry) {
        std::set<std::string> tested;
        const SenseReactPair* alwaysBefore = nullptr;
        for (const SenseReactPair& pair : entry.pairs) {
            bool known = checkSense(pair);
            checkReact(pair);
            if (alwaysBefore) {
                m_diagnostics.warning(
                    pair.where, "this pair can never fire: `" + alwaysBefore->sense + "` at " +
                                    located(alwaysBefore->where) + " is always true before it");
                continue;
            }
            if (!known) continue;
            std::string base = pair.sense;
            bool negated = base.rfind(kNegationPrefix, 0) == 0;
            if (negated) base.erase(0, kNegationPrefix.size());
            if (base == kSenseDefault) {
                if (!negated) alwaysBefore = &pair;
                continue;
            }
            std::string opposite = negated ? base : std::string(kNegationPrefix) + base;
            if (tested.count(pair.sense)) {
                m_diagnostics.warning(pair.where, "this pair can never fire: `" + pair.sense +
                                                      "` was already tested earlier in this entry");
                continue;
            }
            tested.insert(pair.sense);
            if (tested.count(opposite))
                alwaysBefore = &pair; // X then not_X (or the reverse): one is always true
        }
    }

    void checkDefaults() {
        std::set<std::string> seen;
        for (const std::string& name : m_table.defaults) {
            if (!seen.insert(name).second) {
                m_diagnostics.warning(m_table.defaultsWhere,
                                      "`" + name + "` is listed twice in `defaults`");
                continue;
            }
            if (m_switches.count(name)) {
                m_diagnostics.error(m_table.defaultsWhere,
                                    "`" + name +
                                        "` is a table switch; an agent cannot start in it");
            } else if (name == kStateGlobal || isReaction(name) || m_library.stateIndex(name) < 0) {
                std::vector<std::string> states;
                for (const StateDesc& state : m_library.states())
                    if (state.name != kStateGlobal) states.push_back(state.name);
                m_diagnostics.error(m_table.defaultsWhere, "unknown default state `" + name + "`" +
                                                               core::didYouMean(name, states));
            }
        }
    }

    void checkSwitches() {
        for (const auto& [name, entry] : m_switches) {
            std::string whyNot;
            const SenseReactTable* target =
                m_lookup ? m_lookup(entry->switchTable, &whyNot) : nullptr;
            if (!target) {
                m_diagnostics.error(entry->switchWhere, "the table switch `" + name +
                                                            "` names table `" + entry->switchTable +
                                                            "`, which cannot be found" +
                                                            (whyNot.empty() ? "" : ": " + whyNot));
                continue;
            }
            if (!target->startState())
                m_diagnostics.error(entry->switchWhere,
                                    "table `" + entry->switchTable + "` (" + target->path +
                                        ") declares no `defaults`, so a switch to it has no "
                                        "state to start in");
        }
    }

    /** Targets of the pairs that can fire in an entry (stops at the first always-true pair). */
    std::vector<const SenseReactPair*> livePairs(const TableEntry& entry) const {
        std::vector<const SenseReactPair*> live;
        for (const SenseReactPair& pair : entry.pairs) {
            live.push_back(&pair);
            if (pair.sense == kSenseDefault) break;
        }
        return live;
    }

    void analyseGraph() {
        const TableEntry* global = m_table.entry(kStateGlobal);
        std::vector<const TableEntry*> states; // entries of states (not switches, not StateGlobal)
        for (const TableEntry& entry : m_table.entries)
            if (!entry.isSwitch() && entry.state != kStateGlobal && !entry.state.empty())
                states.push_back(&entry);

        // Reachability from the declared defaults. Global pairs apply from every reachable state.
        std::set<std::string> reachable(m_table.defaults.begin(), m_table.defaults.end());
        const bool haveDefaults = !m_table.defaults.empty();
        if (!haveDefaults)
            for (const TableEntry* entry : states)
                reachable.insert(entry->state);
        std::set<std::string> usedSwitches;
        bool changed = true;
        while (changed) {
            changed = false;
            auto follow = [&](const TableEntry& entry) {
                for (const SenseReactPair* pair : livePairs(entry)) {
                    if (m_switches.count(pair->react)) {
                        usedSwitches.insert(pair->react);
                    } else if (!isReaction(pair->react) && reachable.insert(pair->react).second) {
                        changed = true;
                    }
                }
            };
            for (const TableEntry* entry : states)
                if (reachable.count(entry->state)) follow(*entry);
            if (global && !reachable.empty()) follow(*global);
        }
        if (!haveDefaults) {
            m_diagnostics.note(
                m_table.where,
                "the table declares no `defaults`: reachability of its states is not "
                "checked");
        } else {
            for (const TableEntry* entry : states)
                if (!reachable.count(entry->state))
                    m_diagnostics.warning(entry->where,
                                          "state `" + entry->state +
                                              "` is unreachable from the declared defaults (" +
                                              joined(m_table.defaults) + ")");
            for (const auto& [name, entry] : m_switches)
                if (!usedSwitches.count(name))
                    m_diagnostics.warning(entry->where,
                                          "the table switch `" + name +
                                              "` is never reacted to from a reachable state");
        }

        // Which states can be entered by a transition, so that they have a previous state.
        std::set<std::string> withHistory;
        auto enteredFrom = [&](const std::string& from, const SenseReactPair& pair) {
            if (pair.react == kStateDefault) {
                for (const std::string& state : m_table.defaults)
                    if (state != from && withHistory.insert(state).second) changed = true;
            } else if (!isReaction(pair.react) && !m_switches.count(pair.react)) {
                if (pair.react != from && withHistory.insert(pair.react).second) changed = true;
            }
        };
        changed = true;
        while (changed) {
            changed = false;
            bool previousUsable = false;
            for (const TableEntry* entry : states) {
                if (!reachable.count(entry->state)) continue;
                for (const SenseReactPair* pair : livePairs(*entry)) {
                    enteredFrom(entry->state, *pair);
                    if (pair->react == kStatePrevious && withHistory.count(entry->state))
                        previousUsable = true;
                }
            }
            if (global) {
                for (const SenseReactPair* pair : livePairs(*global)) {
                    for (const std::string& from : reachable)
                        enteredFrom(from, *pair);
                    if (pair->react == kStatePrevious && !withHistory.empty())
                        previousUsable = true;
                }
            }
            // Going back to a previous state enters it by a transition: any state that can be
            // left may be gone back to.
            if (previousUsable)
                for (const TableEntry* entry : states)
                    if (reachable.count(entry->state) && !livePairs(*entry).empty() &&
                        withHistory.insert(entry->state).second)
                        changed = true;
        }
        auto warnPrevious = [&](const TableEntry& entry, bool hasHistory) {
            if (hasHistory) return;
            for (const SenseReactPair* pair : livePairs(entry))
                if (pair->react == kStatePrevious)
                    m_diagnostics.warning(
                        pair->reactWhere,
                        entry.state == kStateGlobal
                            ? std::string("`StatePrevious` can never do anything here: no state "
                                          "of this table is ever entered by a transition")
                            : "`StatePrevious` can never do anything here: `" + entry.state +
                                  "` is only ever a starting state, so there is no previous "
                                  "state when the agent is in it");
        };
        for (const TableEntry* entry : states)
            if (reachable.count(entry->state))
                warnPrevious(*entry, withHistory.count(entry->state) > 0);
        if (global) warnPrevious(*global, !withHistory.empty());
    }

    const SenseReactTable& m_table;
    const Library& m_library;
    const TableLookup& m_lookup;
    core::Diagnostics& m_diagnostics;
    std::vector<std::string> m_senseCandidates;
    std::vector<std::string> m_reactionCandidates;
    std::map<std::string, const TableEntry*> m_switches;
};

} // namespace

void validateTable(const SenseReactTable& table, const Library& library, const TableLookup& lookup,
                   core::Diagnostics& diagnostics) {
    TableChecker(table, library, lookup, diagnostics).run();
}

void checkTableFile(const std::string& path, core::Diagnostics& diagnostics) {
    TableCatalog catalog;
    const SenseReactTable* table = catalog.load(path, diagnostics);
    if (!table) return;
    validateTable(
        *table, Library::builtin(),
        [&](const std::string& name, std::string* whyNot) {
            return catalog.find(name, path, whyNot);
        },
        diagnostics);
}

} // namespace kage::ai
