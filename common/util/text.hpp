#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace taut::util {

// Levenshtein distance, for "did you mean" hints on unknown keys and topics.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or empty when none is close (distance above half its length +
// 1).
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

// "a,b,c" -> {"a", "b", "c"}; an empty string gives no parts.
std::vector<std::string> split(std::string_view s, char sep);

std::string join(const std::vector<std::string>& parts, std::string_view sep);

}  // namespace taut::util
