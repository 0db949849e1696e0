#pragma once
// Deck text as it comes from a file or standard input, checked before the lexer sees it: a
// deck is text, so the reading stops at the first NUL byte (a binary file, /dev/zero), at a
// line longer than the line limit and at a total size limit, while reading, not after; and a
// UTF-8 byte-order mark (written by some Windows editors) at the start is dropped.
#include <cstddef>
#include <istream>
#include <string>

namespace polydem::script {

constexpr std::size_t kMaxDeckFileSize = std::size_t{256} << 20;  // bytes

struct DeckTextLimits {
  std::size_t max_line_length = std::size_t{1} << 20;
  std::size_t max_size = kMaxDeckFileSize;
};

// Reads the deck file `path` (`what`: "deck file", "include file", ... for messages). Throws
// polydem::Error naming the file for a directory, a file that cannot be opened, a NUL byte or a
// line or file over the limits (the line number is given).
std::string read_deck_file(const std::string& path, const std::string& what,
                           const DeckTextLimits& limits);
// The same checks on a stream (standard input); `name` names it in messages.
std::string read_deck_stream(std::istream& in, const std::string& name,
                             const DeckTextLimits& limits);

// Text given directly (run_text): drops a leading UTF-8 byte-order mark and throws
// "NAME:LINE: ..." for a NUL byte or a line longer than the limit.
std::string checked_deck_text(std::string text, const std::string& name,
                              const DeckTextLimits& limits);

}  // namespace polydem::script
