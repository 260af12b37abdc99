#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::core {

/** Shortest text that reads back as exactly the same double ("0.1", "1e+20", "3"). */
std::string formatNumber(double value);
/** Shortest text that reads back as exactly the same float. */
std::string formatFloat(float value);

/** Whole-string parses: no leading/trailing garbage, no locale. */
std::optional<double> parseDouble(std::string_view text);
std::optional<long long> parseInteger(std::string_view text);

/** Splits on runs of any of the separator characters; empty pieces are dropped. */
std::vector<std::string_view> splitTokens(std::string_view text,
                                          std::string_view separators = " \t\r\n");

std::string_view trim(std::string_view text);

/** Length of the UTF-8 sequence starting at text[i] (1..4), or 0 when it is malformed there
 *  (a stray continuation byte, a truncated or overlong sequence). */
std::size_t utf8SequenceLength(std::string_view text, std::size_t i);

/** Levenshtein distance, used for did-you-mean suggestions. */
std::size_t editDistance(std::string_view a, std::string_view b);

/**
 * The candidate closest to `word`, if it is close enough to be a plausible typo
 * (distance at most a third of the word's length, and at least 1, case-insensitive).
 */
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

/** " — did you mean `X`?" or "" when nothing is close. */
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

/** JSON string literal with the quotes. */
std::string jsonQuote(std::string_view text);

} // namespace kage::core
