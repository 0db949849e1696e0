#include "util/error.hpp"

#include <cctype>

namespace polydem {

namespace {

constexpr std::size_t kMaxWordLength = kMaxQuotedLength + 40;

bool is_word_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool is_blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

bool continues_a_character(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// `text` cut to at most kMaxQuotedLength bytes: its start and its end around "...", at the
// boundaries of UTF-8 characters (the end of a path, its file name, stays readable).
std::string cut(const std::string& text) {
  std::size_t head = kMaxQuotedLength / 2;
  std::size_t tail = text.size() - (kMaxQuotedLength - head - 3);
  while (head > 0 && continues_a_character(text[head])) --head;
  while (tail < text.size() && continues_a_character(text[tail])) ++tail;
  return text.substr(0, head) + "..." + text.substr(tail);
}

// The closing quote of the quote opened at `open`: the next ' not followed by a letter or digit.
std::size_t closing_quote(const std::string& text, std::size_t open) {
  for (std::size_t k = open + 1; k < text.size(); ++k)
    if (text[k] == '\'' && (k + 1 == text.size() || !is_word_character(text[k + 1]))) return k;
  return std::string::npos;
}

std::string characters(std::size_t count) { return " (" + std::to_string(count) + " characters)"; }

}  // namespace

std::string shorten_long_arguments(const std::string& message) {
  if (message.size() <= kMaxQuotedLength) return message;
  std::string out;
  std::size_t k = 0;
  // Past a quote that closes nowhere no later quote closes either: no search from there (every
  // character is then looked at a bounded number of times, also in a message of quotes only).
  std::size_t no_close_after = std::string::npos;
  while (k < message.size()) {
    const char c = message[k];
    const bool opens_quote = c == '\'' && (k == 0 || !is_word_character(message[k - 1]));
    std::size_t close = std::string::npos;
    if (opens_quote && k < no_close_after) {
      close = closing_quote(message, k);
      if (close == std::string::npos) no_close_after = k;
    }
    if (close != std::string::npos) {
      const std::string quoted = message.substr(k + 1, close - k - 1);
      if (quoted.size() > kMaxQuotedLength)
        out += "'" + cut(quoted) + "'" + characters(quoted.size());
      else
        out += message.substr(k, close - k + 1);
      k = close + 1;
      continue;
    }
    if (!is_blank(c)) {
      std::size_t end = k;
      while (end < message.size() && !is_blank(message[end]) &&
             !(message[end] == '\'' && (end == k || !is_word_character(message[end - 1]))))
        ++end;
      if (end == k) end = k + 1;  // a quote that closes nothing
      const std::string word = message.substr(k, end - k);
      out += word.size() > kMaxWordLength ? cut(word) + characters(word.size()) : word;
      k = end;
      continue;
    }
    out += c;
    ++k;
  }
  return out;
}

}  // namespace polydem
