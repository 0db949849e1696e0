#pragma once
// Errors in polydem are exceptions. The library throws polydem::Error with a message that
// says what is wrong; the interpreter adds the deck file, line and command; main() prints
//   ERROR: deck.in:12: shear: unknown keyword 'strian'
// and exits non-zero. Nothing in the library calls exit().
//
// A message quotes what the deck gave ('strian'), which may be anything up to a line's limit (a
// megabyte): every Error cuts a quoted text longer than kMaxQuotedLength characters, and any
// longer word, to its start and its end around "...", followed by "(N characters)", so that an
// error stays a line a person reads (and a long path keeps its file name). Cutting a cut message
// changes nothing: the interpreter wraps a message in its deck line's prefix, and the text is cut
// once.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace polydem {

constexpr std::size_t kMaxQuotedLength = 200;

// `message` with every single-quoted text of more than kMaxQuotedLength characters cut to that
// many, 'AAA...ZZZ' (900000 characters), and every other blank-free word of more than
// kMaxQuotedLength + 40 cut alike. An apostrophe within a word (the deck's) opens no quote.
std::string shorten_long_arguments(const std::string& message);

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message)
      : std::runtime_error(shorten_long_arguments(message)) {}
};

}  // namespace polydem
