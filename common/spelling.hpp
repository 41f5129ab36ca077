#pragma once
// Closest valid name to a misspelt one, for messages such as "unknown key 'paramters' (did you mean
// 'parameters'?)" and "unknown command 'invrse'".
#include <cstddef>
#include <string>
#include <vector>

namespace jointload {

// Levenshtein distance (insertions, deletions and substitutions of single bytes each cost 1).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `word` when it is within max(2, word.size() / 3) edits, else "". The
// first of equally near candidates wins.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace jointload
