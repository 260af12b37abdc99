#pragma once

#include "runtime/core/Error.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {
struct XmlDocument;
}

namespace kage::gameplay {

struct InputMap;

/** One timed event of scripted input: an action takes a value, or the look direction turns. */
struct InputEvent {
    enum class Kind { Action, Look };
    Kind kind = Kind::Action;
    double time = 0;            // seconds, as written
    long long tick = 0;         // the first tick at or after `time` (firstTickAtOrAfter)
    std::string action;         // Kind::Action: the action's name
    float value = 1.0f;         // Kind::Action: −1..1, held until a later event changes it
    std::optional<float> yaw;   // Kind::Look: degrees about +Y (0 faces −Z, 90 faces +X)
    std::optional<float> pitch; // Kind::Look: degrees, positive looks up
    core::SourceLocation where;
};

/**
 * Scripted input for headless play (`kage play … --input FILE.kinput`, schemas/input.xsd): the
 * same action names as the project's input map, at times in seconds.
 * \code
 * <input>
 *     <look t="0" yaw="90"/>
 *     <action t="0" name="MoveForward" value="1"/>
 *     <action t="0.5" name="Sneak" value="1"/>
 *     <action t="4" name="MoveForward" value="0"/>
 * </input>
 * \endcode
 * An event applies at the first tick at or after its time: tick k runs at time k / rate (rate
 * = the project's fixedStepRate), so the event's tick is ⌈t · rate⌉, computed exactly from the
 * decimal digits written (t="0.1" at 60 Hz is tick 6, never 7 because 0.1 has no exact binary
 * form). Events are written in time order — an event earlier than the one before it is refused,
 * not sorted, so the file reads as its timeline — and events of one tick apply in file order.
 * An action's value (default 1) holds until a later event changes it; `look` sets yaw and/or
 * pitch. `events` are in file (= time) order.
 */
struct InputScript {
    std::string file;
    std::vector<InputEvent> events;
};

/** The longest script, in seconds: past it a time is refused (and --seconds too). */
inline constexpr long long kMaxScriptSeconds = 10000000;

/**
 * The first tick at or after `seconds` (a non-negative decimal: digits, an optional point and
 * digits, no exponent) at `stepRate` ticks per second: ⌈seconds · stepRate⌉. Exact for a whole
 * step rate (every digit is used, no binary rounding); a fractional rate uses the double
 * product. nullopt when the text is not such a decimal or exceeds kMaxScriptSeconds.
 */
std::optional<long long> firstTickAtOrAfter(std::string_view seconds, double stepRate);

/**
 * Reads a .kinput file: XML, schema, then each event's time (a non-negative decimal, not before
 * the previous event's) and, when `map` is given, each action name (unknown names are errors
 * with the closest name of the map). Every error is `file:line:col`; nullopt when any.
 */
std::optional<InputScript> loadInputScript(const std::string& path, const InputMap* map,
                                           double stepRate, core::Diagnostics& diagnostics);
std::optional<InputScript> loadInputScriptText(std::string_view text, const std::string& path,
                                               const InputMap* map, double stepRate,
                                               core::Diagnostics& diagnostics);
std::optional<InputScript> inputScriptFromXml(const io::XmlDocument& document, const InputMap* map,
                                              double stepRate, core::Diagnostics& diagnostics);

} // namespace kage::gameplay
