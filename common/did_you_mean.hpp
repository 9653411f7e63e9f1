#pragma once
// "Did you mean" hints for misspelt keys and names: an edit distance and the rule for when a
// candidate is close enough to be what the user meant.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ob {

//! Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
//! two adjacent characters each count 1 ("densty" -> "density" is 1, "tolerence" -> "tolerance" 1).
std::size_t editDistance(const std::string& a, const std::string& b);

//! The candidate `word` is most likely a misspelling of, or nothing when none is close enough.
//! Close enough: a distance of at most 1 for words of up to 7 characters, 2 up to 11, 3 beyond,
//! and less than half the candidate's length (so "ab" is no misspelling of "xy"). Ties go to the
//! first candidate in order. `word` itself among the candidates is no misspelling (nothing).
std::optional<std::string> closestMatch(const std::string& word, const std::vector<std::string>& candidates);

//! "did you mean `X`?" for closestMatch's answer, "" when there is none.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ob
