#pragma once
// "Did you mean ...?" for unknown words (commands, keywords, thermo keywords, dump kinds): the
// valid words are listed and the closest one is suggested, so a typo costs one reading of the
// error instead of a search through the manual.
#include <string>
#include <vector>

namespace polydem {

// Edit distance with adjacent transpositions (optimal string alignment): the number of
// insertions, deletions, substitutions and swaps of two neighbouring characters that turn `a`
// into `b` ("strian" -> "strain" is 1).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word`, if it is close enough to be a typo: at most 1 edit for
// words of up to 4 characters, 2 up to 8, 3 beyond; or a candidate that starts with `word`
// (an abbreviation, at least 3 characters). Ties go to the first candidate in order. Empty
// when nothing is close.
std::string closest_word(const std::string& word, const std::vector<std::string>& candidates);

// " (available: a, b, c; did you mean 'b'?)" -- or without the suggestion when nothing is
// close. For the end of an "unknown ..." message.
std::string available_words(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace polydem
