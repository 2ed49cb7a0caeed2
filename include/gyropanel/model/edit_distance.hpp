#pragma once
// The distance behind every "did you mean": command names, table columns, profile keys.
#include <cstddef>
#include <string_view>

namespace gyropanel {

enum class LetterCase { Matters, Ignored };

// Optimal string alignment distance: Levenshtein (insert, delete, substitute) plus the swap
// of two adjacent characters, each costing 1 ("headnig" is 1 from "heading").
std::size_t edit_distance(std::string_view a, std::string_view b, LetterCase letter_case = LetterCase::Matters);

}  // namespace gyropanel
