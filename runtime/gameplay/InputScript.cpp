#include "runtime/gameplay/InputScript.h"

#include "runtime/core/Text.h"
#include "runtime/gameplay/InputMap.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Xml.h"

#include <cmath>

namespace kage::gameplay {

namespace {

bool isDigits(std::string_view text) {
    for (char c : text)
        if (c < '0' || c > '9') return false;
    return true;
}

/** ⌈0.fraction · rate⌉ for a whole rate, exactly: the digits times the rate, carried from the
 *  last digit; what carries past the point is the whole part, any non-zero digit left behind
 *  rounds it up. */
long long ceilFractionTimes(std::string_view fraction, long long rate) {
    long long carry = 0;
    bool remainder = false;
    for (auto it = fraction.rbegin(); it != fraction.rend(); ++it) {
        long long product = (*it - '0') * rate + carry;
        remainder = remainder || product % 10 != 0;
        carry = product / 10;
    }
    return carry + (remainder ? 1 : 0);
}

core::SourceLocation locateAttribute(const io::XmlDocument& document, const io::XmlElement& element,
                                     std::string_view name) {
    const io::XmlAttribute* attribute = element.attribute(name);
    return attribute ? document.locate(*attribute) : document.locate(element);
}

/** The event's time and tick; false (reported) when the time is not usable. */
bool readTime(const io::XmlDocument& document, const io::XmlElement& element, double stepRate,
              InputEvent& event, core::Diagnostics& diagnostics) {
    std::string text = std::string(core::trim(element.get("t", "")));
    event.where = locateAttribute(document, element, "t");
    std::optional<double> time = core::parseDouble(text);
    if (!time || !std::isfinite(*time)) {
        diagnostics.error(event.where, "time `" + text + "` is not a finite number of seconds");
        return false;
    }
    if (*time < 0 || (text.size() > 0 && text[0] == '-')) {
        diagnostics.error(event.where, "time `" + text +
                                           "` is negative: times count seconds "
                                           "from the start of play");
        return false;
    }
    std::optional<long long> tick = firstTickAtOrAfter(text, stepRate);
    if (!tick) {
        diagnostics.error(event.where, "time `" + text +
                                           "` must be a decimal number of seconds "
                                           "from 0 to " +
                                           std::to_string(kMaxScriptSeconds));
        return false;
    }
    event.time = *time;
    event.tick = *tick;
    return true;
}

std::optional<float> readFloat(const io::XmlElement& element, std::string_view name) {
    auto text = element.get(name);
    if (!text) return std::nullopt;
    auto value = core::parseDouble(core::trim(*text));
    return value ? std::optional<float>(float(*value)) : std::nullopt;
}

} // namespace

std::optional<long long> firstTickAtOrAfter(std::string_view seconds, double stepRate) {
    seconds = core::trim(seconds);
    if (!seconds.empty() && seconds.front() == '+') seconds.remove_prefix(1);
    std::size_t point = seconds.find('.');
    std::string_view whole = seconds.substr(0, point);
    std::string_view fraction =
        point == std::string_view::npos ? std::string_view() : seconds.substr(point + 1);
    if ((whole.empty() && fraction.empty()) || !isDigits(whole) || !isDigits(fraction))
        return std::nullopt;
    while (whole.size() > 1 && whole.front() == '0')
        whole.remove_prefix(1);
    if (whole.size() > 8) return std::nullopt;
    long long wholeSeconds = whole.empty() ? 0 : std::stoll(std::string(whole));
    if (wholeSeconds > kMaxScriptSeconds ||
        (wholeSeconds == kMaxScriptSeconds && fraction.find_first_not_of('0') != fraction.npos))
        return std::nullopt;
    if (!(stepRate > 0) || !std::isfinite(stepRate)) return std::nullopt;
    if (stepRate == std::floor(stepRate) && stepRate <= 1e6) {
        auto rate = static_cast<long long>(stepRate);
        return wholeSeconds * rate + ceilFractionTimes(fraction, rate);
    }
    auto value = core::parseDouble(seconds);
    if (!value) return std::nullopt;
    return static_cast<long long>(std::ceil(*value * stepRate));
}

std::optional<InputScript> inputScriptFromXml(const io::XmlDocument& document, const InputMap* map,
                                              double stepRate, core::Diagnostics& diagnostics) {
    int before = diagnostics.errorCount();
    InputScript script;
    script.file = document.path;
    std::optional<std::size_t> previous; // index of the event before this one
    std::vector<std::string> actionNames = map ? map->actionNames() : std::vector<std::string>{};
    std::string mapName = !map                        ? ""
                          : !map->packagePath.empty() ? map->packagePath
                          : !map->file.empty()        ? map->file
                                                      : "(none: the project has no input map)";
    for (const io::XmlElement& element : document.root.children) {
        if (element.name != "action" && element.name != "look") continue;
        InputEvent event;
        if (!readTime(document, element, stepRate, event, diagnostics)) continue;
        if (previous && event.time < script.events[*previous].time)
            diagnostics.error(event.where, "time " + core::formatNumber(event.time) +
                                               " is before the " +
                                               core::formatNumber(script.events[*previous].time) +
                                               " of the event at line " +
                                               std::to_string(script.events[*previous].where.line) +
                                               ": write events in time order");
        if (element.name == "action") {
            event.kind = InputEvent::Kind::Action;
            event.action = element.get("name", "");
            event.value = readFloat(element, "value").value_or(1.0f);
            if (map && !map->find(event.action))
                diagnostics.error(locateAttribute(document, element, "name"),
                                  "unknown action `" + event.action + "` (not in the input map " +
                                      mapName + ")" + core::didYouMean(event.action, actionNames));
        } else {
            event.kind = InputEvent::Kind::Look;
            event.yaw = readFloat(element, "yaw");
            event.pitch = readFloat(element, "pitch");
            if (!event.yaw && !event.pitch)
                diagnostics.error(document.locate(element), "<look> needs yaw, pitch or both");
        }
        script.events.push_back(std::move(event));
        previous = script.events.size() - 1;
    }
    if (diagnostics.errorCount() > before) return std::nullopt;
    return script;
}

std::optional<InputScript> loadInputScriptText(std::string_view text, const std::string& path,
                                               const InputMap* map, double stepRate,
                                               core::Diagnostics& diagnostics) {
    auto document = io::loadKageText(text, path, "input", diagnostics);
    if (!document) return std::nullopt;
    return inputScriptFromXml(*document, map, stepRate, diagnostics);
}

std::optional<InputScript> loadInputScript(const std::string& path, const InputMap* map,
                                           double stepRate, core::Diagnostics& diagnostics) {
    auto document = io::loadKageFile(path, "input", diagnostics);
    if (!document) return std::nullopt;
    return inputScriptFromXml(*document, map, stepRate, diagnostics);
}

} // namespace kage::gameplay
