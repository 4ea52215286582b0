#pragma once
// Suggestions for misspelt names ("gama" -> "gamma"), by edit distance.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace obs_track::io {

// Levenshtein distance: the fewest single-character insertions, deletions or substitutions
// that turn `a` into `b`.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a likely typo: at most one edit
// per three letters, rounded up ("tpye" -> "type" takes two), ignoring case; ties go to the
// earlier candidate.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

// "did you mean 'gamma'?" when a candidate is close, else "valid here: a, b, c".
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace obs_track::io
