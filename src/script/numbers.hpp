#pragma once
// Numbers as deck words: one strict syntax for every place that reads a number (command
// arguments, index/string variables used in formulas, expression literals), and one format for
// every place that prints one (${NAME} of an equal-style variable, $(EXPR)).
#include <optional>
#include <string>
#include <string_view>

namespace polydem::script {

// A whole word as a finite number: optional sign, digits with an optional '.', an optional
// exponent ("200e3", "-1.5E-3", ".5"). No "inf", "nan", hex or surrounding blanks: a typo in a
// deck must not become a number.
std::optional<double> read_number(std::string_view word);

// A whole word as an integer that fits a long: optional sign, digits only.
std::optional<long> read_integer(std::string_view word);

// Length of the number literal at the start of `text` (same syntax as read_number without the
// sign); 0 when `text` does not start with a digit or '.'.
std::size_t number_literal_length(std::string_view text);

// %.15g, as LAMMPS prints immediate values: 0.5 -> "0.5", 10.25 -> "10.25", 2e5 -> "200000".
// Negative zero prints as "0".
std::string format_number(double value);

}  // namespace polydem::script
