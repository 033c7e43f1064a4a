// Small text helpers shared by the scenario parser, the command line and every table of numbers.
#pragma once

#include <string>
#include <vector>

namespace polywall {

// Levenshtein distance between two words.
int edit_distance(const std::string& a, const std::string& b);
// The candidate closest to `word`, or "" when even the closest needs more than a third of its letters
// changed.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);
// What every file reader says of a key outside `allowed`: the nearest valid key, or the valid keys.
std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed);

// "a, b and c" (or "a, b or c" with last = " or "): the words in order, for messages and captions.
std::string joined_words(const std::vector<std::string>& words, const char* last = " and ");

// A number for a table cell: up to `significant` digits, no trailing zeros, no exponent for the
// magnitudes polywall shows (1e-4 .. 1e6); nan is "n/a", infinities "∞" and "−∞".
std::string format_number(double v, int significant = 4);

}  // namespace polywall
