// Small text helpers shared by the scenario parser and the command line.
#pragma once

#include <string>
#include <vector>

namespace polywall {

// Levenshtein distance between two words.
int edit_distance(const std::string& a, const std::string& b);
// The candidate closest to `word`, or "" when even the closest needs more than a third of its letters changed.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace polywall
