#include "runtime/gameplay/Statistics.h"

#include "runtime/core/Text.h"
#include "runtime/io/File.h"

namespace kage::gameplay {

namespace {

std::string jsonStrings(const std::vector<std::string>& list) {
    std::string json = "[";
    for (std::size_t i = 0; i < list.size(); ++i)
        json += (i ? "," : "") + core::jsonQuote(list[i]);
    return json + "]";
}

} // namespace

std::string statisticsJson(const Session& session) {
    const ScoreState& s = session.score;
    std::string json = "{\"ended\":";
    json += session.ended ? core::jsonQuote(*session.ended) : "null";
    json += ",\"endTitle\":";
    json += session.ended ? core::jsonQuote(session.endTitle) : "null";
    json += ",\"endedTick\":" + std::to_string(session.endedTick);
    json += ",\"ticks\":" + std::to_string(session.ticks);
    json += ",\"points\":" + std::to_string(s.points);
    json += ",\"pickups\":" + std::to_string(s.pickups);
    json += ",\"detections\":" + std::to_string(s.detections);
    json += ",\"alerts\":" + std::to_string(s.alerts);
    json += ",\"kills\":" + std::to_string(s.kills);
    json += ",\"awards\":" + jsonStrings(s.awards);
    json += ",\"collected\":" + jsonStrings(session.pickups);
    return json + "}";
}

bool writeStatistics(const Session& session, const std::string& path, std::string* error) {
    return io::writeFileAtomically(path, statisticsJson(session) + "\n", error);
}

} // namespace kage::gameplay
