#pragma once
// The first stage of reading a deck, as in LAMMPS: physical lines become logical lines (`&`
// continuation, multi-line triple quotes), then a logical line loses its `#` comment and is
// split into words. Variable substitution happens between those two steps (substitution.hpp).
//
// Quotes: a quote character opens a quoted text only at the start of a word (at the line start
// or after a blank); elsewhere it is an ordinary character, so `don't` is one word. The three
// quotes are ', " and """; the text up to the same closing quote is one word, quotes removed,
// and nothing in it is special (no comment, no substitution, no other quote). A closing quote
// must be followed by a blank or the end of the line. Every stage uses the same two helpers
// below, so they can never disagree about what is quoted.
#include <cstddef>
#include <string>
#include <vector>

namespace polydem::script {

// One logical line of a deck and the number of its first physical line (1-based).
struct DeckLine {
  int number = 0;
  std::string text;
};

// Splits deck text into logical lines. A line whose last non-blank character is '&' continues
// on the next one: the '&' and the line break are removed and nothing is inserted, so
// "is &" + "continued" reads "is continued". A `"""` left open continues the text on the next
// line with the line break kept. A trailing '\r' (Windows line ends) is dropped.
std::vector<DeckLine> split_lines(const std::string& deck_text);

// Length of the quote that opens at `pos` (3 for """, 1 for ' or "), or 0 if none opens there.
std::size_t quote_opening(const std::string& line, std::size_t pos);

// Position just after the quote that opened at `pos` with `length` characters closes. Throws
// polydem::Error "unbalanced quotes: no closing ..." when it does not close.
std::size_t quote_closing(const std::string& line, std::size_t pos, std::size_t length);

// The line without its comment: from the first '#' outside quotes to the end.
std::string strip_comment(const std::string& line);

// The words of a comment-free line, quotes removed. Throws polydem::Error for unbalanced
// quotes and for a closing quote followed by another character.
std::vector<std::string> split_words(const std::string& line);

}  // namespace polydem::script
