#pragma once

#include "runtime/ai/TableSet.h"

#include <cstdint>

namespace kage::ai {

/** One change of state made by a think tick: which pair of which entry fired, from where to where.
 */
struct Transition {
    int fromState = -1;
    int fromTable = -1;
    int toState = -1;
    int toTable = -1;
    int entryState = -1; // library index of the entry's state; -1 for the StateGlobal entry
    const CompiledPair* pair = nullptr;
};

/**
 * What a state machine calls while it runs: the states' Enter/Execute/Exit (an agent forwards
 * them to the library's states; the tester records nothing) and each transition (debugging,
 * `kage fsm --format jsonl`). Every method has an empty default.
 */
class StateHooks {
public:
    virtual ~StateHooks() = default;
    virtual void enter(int /*state*/, int /*table*/) {}
    virtual void execute(int /*state*/) {}
    virtual void exit(int /*state*/, int /*table*/) {}
    virtual void transition(const Transition& /*transition*/) {}
};

/**
 * The sense-react state machine of one agent: the semantics of the SSMap language.
 *
 * One think tick (think()):
 *  a. Execute(current state), then Execute(global state).
 *  b. The entry of the current table named after the current state *as the tick starts* is
 *     walked in file order; the first pair whose sense is true fires its reaction and ends the
 *     entry.
 *  c. The same with the StateGlobal entry of that table.
 *  d. Reactions: a state S other than the current one: previous := current, current := S,
 *     Exit(previous), Enter(S); S = current: nothing. StatePrevious: to the previous state
 *     (and its table), nothing while there is none. StateDefault: to the agent's default state
 *     in the table it started with. DoNothing: nothing, but the entry still ends. A table switch:
 *     Exit(current), previous := current, the table becomes the switch's, current := that
 *     table's start state, Enter(it).
 *  e. `not_X` is the negation of X; `Default` is always true.
 *  f. start() enters the default state once.
 *  g. No cascade: a state entered in step b waits for the next tick; the order of entries in a
 *     file never changes behaviour.
 *
 * Senses are read through `senses(slot)`, a callable returning the value of a sense slot
 * (see CompiledPair) for this tick; it must return the same value every time within a tick.
 * \code
 * StateMachine machine(tables, 0, tables.table(0).startState, library.stateIndex("StateGlobal"));
 * machine.start(&hooks);
 * machine.think([&](int slot) { return values[slot] != 0; }, &hooks);
 * \endcode
 */
class StateMachine {
public:
    StateMachine(const TableSet& tables, int startTable, int defaultState, int globalState = -1);

    /** Enters the default state (rule f). */
    void start(StateHooks* hooks = nullptr);

    /** One think tick; returns the number of pairs whose sense was evaluated. */
    template <class Senses> int think(const Senses& senses, StateHooks* hooks = nullptr);

    int currentState() const { return m_current; }
    int currentTable() const { return m_table; }
    int previousState() const { return m_previous; }
    int previousTable() const { return m_previousTable; }
    int defaultState() const { return m_default; }
    int startTable() const { return m_startTable; }
    int globalState() const { return m_global; }
    const TableSet& tables() const { return *m_tables; }

private:
    template <class Senses>
    int walk(const CompiledTable& table, PairRange range, int entryState, const Senses& senses,
             StateHooks* hooks);
    void react(const CompiledPair& pair, int entryState, StateHooks* hooks);
    void goTo(int state, int table, const CompiledPair& pair, int entryState, StateHooks* hooks);

    const TableSet* m_tables;
    int m_startTable;
    int m_default;
    int m_global;
    int m_table;
    int m_current;
    int m_previous = -1;
    int m_previousTable = -1;
};

template <class Senses>
inline int StateMachine::walk(const CompiledTable& table, PairRange range, int entryState,
                              const Senses& senses, StateHooks* hooks) {
    const CompiledPair* pairs = table.pairs.data();
    for (std::uint32_t i = range.begin; i < range.end; ++i) {
        const CompiledPair& pair = pairs[i];
        if (bool(senses(int(pair.senseSlot))) != bool(pair.negate)) {
            react(pair, entryState, hooks);
            return int(i - range.begin + 1);
        }
    }
    return int(range.end - range.begin);
}

template <class Senses> inline int StateMachine::think(const Senses& senses, StateHooks* hooks) {
    if (hooks) {
        hooks->execute(m_current);
        if (m_global >= 0) hooks->execute(m_global);
    }
    // Both entries come from the table and state as they are when the tick starts (rule g).
    const CompiledTable& table = m_tables->table(m_table);
    const int state = m_current;
    int evaluated = 0;
    if (state >= 0)
        evaluated += walk(table, table.entries[std::size_t(state)], state, senses, hooks);
    evaluated += walk(table, table.global, -1, senses, hooks);
    return evaluated;
}

} // namespace kage::ai
