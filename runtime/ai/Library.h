#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::ai {

struct AgentContext;

/** The words of the SSMap language that are not senses or states of the library. */
inline constexpr std::string_view kSenseDefault = "Default"; // a sense that is always true
inline constexpr std::string_view kNegationPrefix = "not_";  // not_SenseSeePlayer
inline constexpr std::string_view kStateGlobal =
    "StateGlobal"; // the entry walked after the current one
inline constexpr std::string_view kStatePrevious =
    "StatePrevious"; // reaction: back to the previous state
inline constexpr std::string_view kStateDefault =
    "StateDefault"; // reaction: the agent's default state
inline constexpr std::string_view kDoNothing =
    "DoNothing"; // reaction: no change, but the entry ends

/**
 * One sense: a yes/no question an agent asks about the world once per think tick
 * (SenseSeePlayer). `check` reads the world through the interfaces in World.h; a composite
 * sense asks other senses through the context (SensePriAttacked asks SensePlayerFacingAgent).
 * The world may be partly absent (no player yet): a sense then answers false.
 */
struct SenseDesc {
    std::string name;
    std::string doc;
    /** The agent properties (and world facts) it reads, for the studio and docs/behaviour.md. */
    std::vector<std::string> reads;
    std::function<bool(AgentContext&)> check;
};

/** One state an agent can be in (StatePatrol) with what happens on entering, each tick, and on
 * leaving. */
struct StateDesc {
    std::string name;
    std::string doc;
    std::vector<std::string> reads;
    std::function<void(AgentContext&)> enter;
    std::function<void(AgentContext&)> execute;
    std::function<void(AgentContext&)> exit;
};

/**
 * The senses and states that tables may name, each registered once. Tables are compiled
 * against a library: sense and state names become indices into it, so the think tick
 * compares integers, never strings. Registering one more sense is one call:
 * \code
 * library.addSense({"SenseAgentHurt", "True when the agent has lost health.", {"health", "agent:
 * health"},
 *                   [](AgentContext& c) { return c.body && c.body->health() < c.properties->health;
 * }}); \endcode The built-in library (builtin()) holds everything the thesis's chapter 5 names.
 */
class Library {
public:
    /** Adds a sense; a second one of the same name replaces the first (returns its index). */
    int addSense(SenseDesc sense);
    int addState(StateDesc state);

    /** Index of a sense or state, or -1. */
    int senseIndex(std::string_view name) const;
    int stateIndex(std::string_view name) const;

    const std::vector<SenseDesc>& senses() const { return m_senses; }
    const std::vector<StateDesc>& states() const { return m_states; }
    const SenseDesc& sense(int index) const { return m_senses.at(std::size_t(index)); }
    const StateDesc& state(int index) const { return m_states.at(std::size_t(index)); }

    std::vector<std::string> senseNames() const;
    std::vector<std::string> stateNames() const;

    /** The senses and states of the thesis's guard behaviour (table 5.2 and chapter 5), built once.
     */
    static const Library& builtin();

private:
    std::vector<SenseDesc> m_senses;
    std::vector<StateDesc> m_states;
};

/** Fills a library with the built-in senses and states (what builtin() holds). */
void registerBuiltinLibrary(Library& library);

} // namespace kage::ai
