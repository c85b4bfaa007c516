#pragma once
// "Did you mean" for names people type: a misspelled task key (`updat`), definition field
// (`postion`) or method (`vessel:volumee`) is told the nearest known name. Distance is
// Levenshtein's with adjacent transpositions counting one (`tiem_limit` is one from
// `time_limit`), so the commonest typos -- a letter missing, extra, wrong or swapped -- are
// all one step.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace pourlab::script {

/// Edits (insert, delete, substitute, swap two neighbours) from a to b.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The known name nearest to `word` when it is near enough to be a typo of it (at most a
/// third of its length in edits, and at least 1; the first of equals), else empty.
std::string nearest_name(std::string_view word, std::span<const std::string_view> known);

/// " (did you mean 'update'?)" or empty, to append to a message.
std::string did_you_mean(std::string_view word, std::span<const std::string_view> known);

}  // namespace pourlab::script
