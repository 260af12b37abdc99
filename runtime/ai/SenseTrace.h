#pragma once

#include "runtime/ai/StateMachine.h"
#include "runtime/core/Error.h"

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace kage::ai {

/**
 * Sense values tick by tick, read from a CSV file: the header names senses (full names), each
 * following row gives 0 or 1 per column for one think tick (the first data row is tick 1).
 * Senses not in the header are false; every sense, a composite one's too, comes from the
 * trace. CRLF line ends and blank lines are accepted; anything else is a located error.
 * \code
 * SenseSeePlayer,SenseHearPlayer
 * 0,1
 * 1,0
 * \endcode
 */
struct SenseTrace {
    std::string path;
    std::vector<std::string> columns;
    int slotCount = 0;
    /** One row per tick, one value per sense slot (slot 0, Default, is always 1). */
    std::vector<std::vector<std::uint8_t>> ticks;
};

std::optional<SenseTrace> readSenseTrace(std::string_view text, const std::string& path,
                                         const Library& library, core::Diagnostics& diagnostics);
std::optional<SenseTrace> readSenseTraceFile(const std::string& path, const Library& library,
                                             core::Diagnostics& diagnostics);

enum class TraceFormat { Csv, Jsonl };

/**
 * Runs an agent's state machine over a trace, exactly as an agent in a level would think
 * (StateMachine), with `defaultState` as the agent's default in table 0 of `tables`. csv
 * writes `tick,state` and then the current state after each tick; jsonl writes one object per
 * transition: {"tick","from","to","table","entry","sense"} (StatePrevious and StateDefault
 * resolved to the state reached; nothing for DoNothing or a reaction to the current state).
 */
void runTrace(const TableSet& tables, int defaultState, const SenseTrace& trace, TraceFormat format,
              std::ostream& out);

} // namespace kage::ai
