#pragma once

#include "runtime/gameplay/Session.h"

#include <string>

namespace kage::gameplay {

/**
 * The session's statistics as one JSON object (what `kage play --stats FILE` writes):
 * \code
 * {"ended":"target reached","endTitle":"Mission complete","endedTick":212,"ticks":213,
 *  "points":600,"pickups":1,"detections":0,"alerts":0,"kills":0,
 *  "awards":["Ghost","Collector"],"collected":["Scroll1"]}
 * \endcode
 * `ended` and `endTitle` are null and `endedTick` -1 while the mission runs.
 */
std::string statisticsJson(const Session& session);

/** Writes statisticsJson (and a newline) to `path` atomically (io::writeFileAtomically).
 *  Returns false with the reason in `error`. */
bool writeStatistics(const Session& session, const std::string& path, std::string* error = nullptr);

} // namespace kage::gameplay
