#include "runtime/ai/StateMachine.h"

namespace kage::ai {

StateMachine::StateMachine(const TableSet& tables, int startTable, int defaultState,
                           int globalState)
    : m_tables(&tables), m_startTable(startTable), m_default(defaultState), m_global(globalState),
      m_table(startTable), m_current(defaultState) {}

void StateMachine::start(StateHooks* hooks) {
    m_table = m_startTable;
    m_current = m_default;
    m_previous = -1;
    m_previousTable = -1;
    if (hooks && m_current >= 0) hooks->enter(m_current, m_table);
}

void StateMachine::goTo(int state, int table, const CompiledPair& pair, int entryState,
                        StateHooks* hooks) {
    if (state < 0 || (state == m_current && table == m_table)) return;
    Transition transition{m_current, m_table, state, table, entryState, &pair};
    m_previous = m_current;
    m_previousTable = m_table;
    m_current = state;
    m_table = table;
    if (hooks) {
        hooks->exit(m_previous, m_previousTable);
        hooks->enter(m_current, m_table);
        hooks->transition(transition);
    }
}

void StateMachine::react(const CompiledPair& pair, int entryState, StateHooks* hooks) {
    switch (pair.kind) {
    case ReactKind::DoNothing:
        return;
    case ReactKind::State:
        goTo(pair.target, m_table, pair, entryState, hooks);
        return;
    case ReactKind::Previous:
        if (m_previous >= 0) goTo(m_previous, m_previousTable, pair, entryState, hooks);
        return;
    case ReactKind::Default:
        goTo(m_default, m_startTable, pair, entryState, hooks);
        return;
    case ReactKind::Switch: {
        const int start = m_tables->table(pair.target).startState;
        if (start < 0) return; // compile() refuses such sets; never reached
        Transition transition{m_current, m_table, start, pair.target, entryState, &pair};
        if (hooks) hooks->exit(m_current, m_table);
        m_previous = m_current;
        m_previousTable = m_table;
        m_table = pair.target;
        m_current = start;
        if (hooks) {
            hooks->enter(m_current, m_table);
            hooks->transition(transition);
        }
        return;
    }
    }
}

} // namespace kage::ai
