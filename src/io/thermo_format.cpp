#include "io/thermo_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "util/error.hpp"

namespace polydem {

namespace {

constexpr int kMaxWidth = 64;  // widths and precisions beyond this are not thermo columns

// Reads up to two digits at text[pos] (a width or a precision); -1 when there are none.
int read_small_number(const std::string& text, std::size_t& pos, const std::string& format) {
  if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos]))) return -1;
  int value = 0;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) {
    value = value * 10 + (text[pos++] - '0');
    if (value > kMaxWidth)
      throw Error("thermo format '" + format + "': width or precision above " +
                  std::to_string(kMaxWidth));
  }
  return value;
}

}  // namespace

CellFormat CellFormat::parse(const std::string& format) {
  CellFormat cell;
  cell.text_ = format;
  int conversions = 0;
  for (std::size_t pos = 0; pos < format.size(); ++pos) {
    const char c = format[pos];
    if (c != '%') {
      if (!std::isprint(static_cast<unsigned char>(c)) ||
          std::isspace(static_cast<unsigned char>(c)))
        throw Error("thermo format '" + format + "': only printable characters, no blanks");
      cell.printf_ += c;
      continue;
    }
    if (pos + 1 < format.size() && format[pos + 1] == '%') {
      cell.printf_ += "%%";
      ++pos;
      continue;
    }
    const std::size_t start = pos++;
    while (pos < format.size() && std::string("-+ #0").find(format[pos]) != std::string::npos)
      ++pos;
    cell.width_ = std::max(0, read_small_number(format, pos, format));
    if (pos < format.size() && format[pos] == '.') {
      ++pos;
      read_small_number(format, pos, format);
    }
    if (pos >= format.size())
      throw Error("thermo format '" + format + "': the conversion is incomplete");
    const char conversion = format[pos];
    const std::string spec = format.substr(start, pos - start);
    if (conversion == 'd' || conversion == 'i') {
      cell.integer_ = true;
      cell.printf_ += spec + "l" + conversion;
    } else if (std::string("eEfFgG").find(conversion) != std::string::npos) {
      cell.printf_ += spec + conversion;
    } else {
      throw Error("thermo format '" + format + "': conversion '%" + std::string(1, conversion) +
                  "' is not one of %d %i %e %E %f %F %g %G");
    }
    ++conversions;
  }
  if (conversions != 1)
    throw Error("thermo format '" + format + "' must hold exactly one conversion such as %g or %d");
  return cell;
}

double clean_value(double value) {
  if (value == 0.0) return 0.0;  // -0 == 0: the sign of a zero is gone
  if (std::isnan(value)) return std::numeric_limits<double>::quiet_NaN();
  return value;
}

namespace {
// snprintf into a string of the size it needs (a user's text around the conversion can be long).
template <typename Value>
std::string print_one(const std::string& format, Value value) {
  const int n = std::snprintf(nullptr, 0, format.c_str(), value);
  if (n <= 0) return "";
  std::string text(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(text.data(), text.size(), format.c_str(), value);
  text.pop_back();
  return text;
}
}  // namespace

std::string CellFormat::format(double value) const {
  value = clean_value(value);
  if (!integer_) return print_one(printf_, value);
  if (std::isfinite(value) && std::fabs(value) < 9.0e18)
    return print_one(printf_, std::lround(value));
  // No integer holds it: print it as a real of the same width.
  return print_one(width_ > 0 ? "%" + std::to_string(width_) + "g" : std::string("%g"), value);
}

bool is_integer_keyword(const std::string& keyword) {
  return keyword == "step" || keyword == "atoms" || keyword == "particles" || keyword == "npart" ||
         keyword == "ncontacts";
}

void ThermoFormats::set_line(const std::string& formats) {
  std::istringstream words(formats);
  std::vector<CellFormat> line;
  for (std::string word; words >> word;) line.push_back(CellFormat::parse(word));
  if (line.empty()) throw Error("format line needs at least one format");
  line_ = std::move(line);
}

void ThermoFormats::set_int(const std::string& format) {
  CellFormat cell = CellFormat::parse(format);
  if (!cell.integer()) throw Error("format int '" + format + "' must be an integer format (%d)");
  int_ = {cell};
}

void ThermoFormats::set_float(const std::string& format) {
  CellFormat cell = CellFormat::parse(format);
  if (cell.integer()) throw Error("format float '" + format + "' must be a real format (%g)");
  float_ = {cell};
}

void ThermoFormats::set_column(int position, const std::string& format) {
  if (position < 1) throw Error("format column numbers start at 1");
  columns_[position] = CellFormat::parse(format);
}

void ThermoFormats::set_keyword(const std::string& keyword, const std::string& format) {
  keywords_[keyword] = CellFormat::parse(format);
}

void ThermoFormats::reset() { *this = ThermoFormats{}; }

CellFormat ThermoFormats::for_column(std::size_t index, const std::string& keyword) const {
  const auto column = columns_.find(static_cast<int>(index) + 1);
  if (column != columns_.end()) return column->second;
  const auto named = keywords_.find(keyword);
  if (named != keywords_.end()) return named->second;
  if (index < line_.size()) return line_[index];
  const bool integer = is_integer_keyword(keyword);
  if (integer && !int_.empty()) return int_.front();
  if (!integer && !float_.empty()) return float_.front();
  if (keyword == "step") return CellFormat::parse("%10d");
  return CellFormat::parse(integer ? "%14d" : "%14.7g");
}

void ThermoFormats::check_columns(const std::vector<std::string>& keywords) const {
  if (line_.size() > keywords.size())
    throw Error("thermo_modify format line has " + std::to_string(line_.size()) +
                " formats for the " + std::to_string(keywords.size()) +
                " columns of thermo_style: give one per column");
  for (std::size_t k = 0; k < keywords.size(); ++k) {
    const CellFormat cell = for_column(k, keywords[k]);
    if (cell.integer() && !is_integer_keyword(keywords[k]))
      throw Error("thermo column " + std::to_string(k + 1) + " (" + keywords[k] +
                  ") holds real numbers: its format '" + cell.text() +
                  "' is an integer format, which would round them; use %e, %f or %g");
  }
}

}  // namespace polydem
