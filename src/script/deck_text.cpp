#include "script/deck_text.hpp"

#include <filesystem>
#include <fstream>

#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr char kByteOrderMark[] = "\xEF\xBB\xBF";

// Follows the text as it grows, chunk by chunk: line number and length of the current line.
class TextChecker {
public:
  TextChecker(const std::string& name, const DeckTextLimits& limits)
      : name_(name), limits_(limits) {}

  void add(const char* data, std::size_t size) {
    for (std::size_t k = 0; k < size; ++k) {
      const char c = data[k];
      if (c == '\n') {
        ++line_;
        column_ = 0;
        continue;
      }
      ++column_;
      if (c == '\0')
        fail("a NUL byte at column " + std::to_string(column_) + ": a deck is text (binary file?)");
      if (column_ > limits_.max_line_length)
        fail("line longer than " + std::to_string(limits_.max_line_length) + " characters");
    }
    size_ += size;
    if (size_ > limits_.max_size)
      fail("more than " + std::to_string(limits_.max_size) + " bytes: too large for a deck");
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(name_ + ":" + std::to_string(line_) + ": " + what);
  }
  const std::string& name_;
  const DeckTextLimits& limits_;
  std::size_t line_ = 1;
  std::size_t column_ = 0;
  std::size_t size_ = 0;
};

std::string without_byte_order_mark(std::string text) {
  if (text.compare(0, 3, kByteOrderMark) == 0) text.erase(0, 3);
  return text;
}

}  // namespace

std::string read_deck_stream(std::istream& in, const std::string& name,
                             const DeckTextLimits& limits) {
  TextChecker checker(name, limits);
  std::string text;
  char buffer[65536];
  while (in) {
    in.read(buffer, sizeof buffer);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    checker.add(buffer, got);
    text.append(buffer, got);
  }
  if (in.bad()) throw Error("cannot read " + name);
  return without_byte_order_mark(std::move(text));
}

std::string read_deck_file(const std::string& path, const std::string& what,
                           const DeckTextLimits& limits) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw Error("cannot open " + what + " '" + path + "': it is a directory");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error("cannot open " + what + " '" + path + "'");
  return read_deck_stream(file, path, limits);
}

std::string checked_deck_text(std::string text, const std::string& name,
                              const DeckTextLimits& limits) {
  TextChecker checker(name, limits);
  checker.add(text.data(), text.size());
  return without_byte_order_mark(std::move(text));
}

}  // namespace polydem::script
