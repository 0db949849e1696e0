#include "script/lexer.hpp"

#include <cctype>

#include "util/error.hpp"

namespace polydem::script {

namespace {

bool is_blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// True when a `"""` opened on this (partial) logical line is still open at its end, so the
// logical line goes on with the next physical line.
bool ends_inside_triple_quote(const std::string& line) {
  std::size_t pos = 0;
  while (pos < line.size()) {
    if (line[pos] == '#') return false;
    std::size_t length = quote_opening(line, pos);
    if (length == 0) {
      ++pos;
      continue;
    }
    std::size_t close = line.find(std::string(length, line[pos]), pos + length);
    if (close == std::string::npos) return length == 3;
    pos = close + length;
  }
  return false;
}

// Removes a continuation '&' (the last non-blank character) and what follows it; returns
// whether there was one.
bool remove_continuation(std::string& line) {
  std::size_t last = line.find_last_not_of(" \t\r\f\v");
  if (last == std::string::npos || line[last] != '&') return false;
  line.erase(last);
  return true;
}

}  // namespace

std::vector<DeckLine> split_lines(const std::string& deck_text) {
  std::vector<DeckLine> lines;
  std::size_t pos = 0;
  int physical = 0;
  bool continuing = false;
  while (pos < deck_text.size()) {
    std::size_t end = deck_text.find('\n', pos);
    if (end == std::string::npos) end = deck_text.size();
    std::string text = deck_text.substr(pos, end - pos);
    pos = end + 1;
    ++physical;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (!continuing) {
      lines.push_back({physical, std::string()});
    }
    std::string& logical = lines.back().text;
    logical += text;
    if (remove_continuation(logical)) {
      continuing = true;
    } else if (ends_inside_triple_quote(logical)) {
      logical += '\n';
      continuing = true;
    } else {
      continuing = false;
    }
  }
  return lines;
}

std::size_t quote_opening(const std::string& line, std::size_t pos) {
  if (pos >= line.size()) return 0;
  char c = line[pos];
  if (c != '"' && c != '\'') return 0;
  if (pos > 0 && !is_blank(line[pos - 1])) return 0;
  if (line.compare(pos, 3, "\"\"\"") == 0) return 3;
  return 1;
}

std::size_t quote_closing(const std::string& line, std::size_t pos, std::size_t length) {
  std::string quote(length, line[pos]);
  std::size_t close = line.find(quote, pos + length);
  if (close == std::string::npos) {
    throw Error("unbalanced quotes: no closing " + quote + " for the quote opened at column " +
                std::to_string(pos + 1));
  }
  return close + length;
}

std::string strip_comment(const std::string& line) {
  std::size_t pos = 0;
  while (pos < line.size()) {
    if (line[pos] == '#') return line.substr(0, pos);
    std::size_t length = quote_opening(line, pos);
    pos = length == 0 ? pos + 1 : quote_closing(line, pos, length);
  }
  return line;
}

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::size_t pos = 0;
  while (true) {
    while (pos < line.size() && is_blank(line[pos])) ++pos;
    if (pos >= line.size()) return words;
    std::size_t length = quote_opening(line, pos);
    if (length == 0) {
      std::size_t end = pos;
      while (end < line.size() && !is_blank(line[end])) ++end;
      words.push_back(line.substr(pos, end - pos));
      pos = end;
      continue;
    }
    std::size_t end = quote_closing(line, pos, length);
    if (end < line.size() && !is_blank(line[end])) {
      throw Error("a closing quote must be followed by a blank, found '" +
                  std::string(1, line[end]) + "' at column " + std::to_string(end + 1));
    }
    words.push_back(line.substr(pos + length, end - pos - 2 * length));
    pos = end;
  }
}

}  // namespace polydem::script
