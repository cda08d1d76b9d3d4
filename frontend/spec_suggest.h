#pragma once
/// \file
/// "Did you mean" suggestions for misspelt names in specs: an edit distance
/// and the choice of the closest candidate.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ltlc::spec {

/// Edit distance (Levenshtein with adjacent transpositions), for "did you mean" notes.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `word` if it is close enough to be a likely typo.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace ltlc::spec
