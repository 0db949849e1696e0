#include "script/numbers.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace polydem::script {

namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::size_t count_digits(std::string_view text, std::size_t from) {
  std::size_t end = from;
  while (end < text.size() && is_digit(text[end])) ++end;
  return end - from;
}

}  // namespace

std::size_t number_literal_length(std::string_view text) {
  std::size_t length = count_digits(text, 0);
  std::size_t mantissa_digits = length;
  if (length < text.size() && text[length] == '.') {
    std::size_t fraction = count_digits(text, length + 1);
    mantissa_digits += fraction;
    length += 1 + fraction;
  }
  if (mantissa_digits == 0) return 0;
  // An exponent counts only when digits follow it, so "2e" is the literal "2" followed by 'e'
  // (which the caller then reports as unexpected text).
  if (length < text.size() && (text[length] == 'e' || text[length] == 'E')) {
    std::size_t sign = length + 1;
    if (sign < text.size() && (text[sign] == '+' || text[sign] == '-')) ++sign;
    std::size_t exponent_digits = count_digits(text, sign);
    if (exponent_digits > 0) length = sign + exponent_digits;
  }
  return length;
}

std::optional<double> read_number(std::string_view word) {
  std::size_t sign = (!word.empty() && (word[0] == '+' || word[0] == '-')) ? 1 : 0;
  std::string_view unsigned_part = word.substr(sign);
  std::size_t length = number_literal_length(unsigned_part);
  if (length == 0 || length != unsigned_part.size()) return std::nullopt;
  // from_chars does not accept a leading '+' and is independent of the C locale.
  double value = 0.0;
  auto [end, error] = std::from_chars(unsigned_part.data(), unsigned_part.data() + length, value);
  if (error != std::errc() || end != unsigned_part.data() + length || !std::isfinite(value)) {
    return std::nullopt;
  }
  return (sign == 1 && word[0] == '-') ? -value : value;
}

std::optional<long> read_integer(std::string_view word) {
  std::size_t sign = (!word.empty() && (word[0] == '+' || word[0] == '-')) ? 1 : 0;
  std::string_view digits = word.substr(sign);
  if (digits.empty() || count_digits(digits, 0) != digits.size()) return std::nullopt;
  const char* first = (sign == 1 && word[0] == '-') ? word.data() : digits.data();
  long value = 0;
  auto [end, error] = std::from_chars(first, word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

std::string format_number(double value) {
  if (value == 0.0) value = 0.0;  // turns -0 into 0
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

}  // namespace polydem::script
