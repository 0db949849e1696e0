#pragma once
// The printf formats of thermo columns (`thermo_modify format`, as in LAMMPS). A user's format
// is checked before it is used: optional text, exactly one conversion -- %d or %i for an
// integer, %e %E %f %F %g %G for a real -- with flags, a width and a precision, optional text
// ("%%" is a percent sign). Anything else (%s, %n, two conversions) is refused, so no format
// can read memory it should not.
#include <map>
#include <string>
#include <vector>

namespace polydem {

class CellFormat {
public:
  // Throws polydem::Error naming `format`.
  static CellFormat parse(const std::string& format);
  bool integer() const { return integer_; }
  int width() const { return width_; }               // 0 when the format gives none
  const std::string& text() const { return text_; }  // as the user wrote it
  // The value printed; -0 prints as 0 and NaN without a sign. An integer format rounds the
  // value; a non-finite value is printed as a real whatever the format.
  std::string format(double value) const;

private:
  std::string text_;
  std::string printf_;  // the checked format, with the 'l' length of a long for integers
  bool integer_ = false;
  int width_ = 0;
};

// -0 -> 0 and -NaN -> NaN: a zero stress prints as 0, whatever sign the sum had.
double clean_value(double value);

// Thermo keywords whose values are counts (step, ncontacts, ...), printed as integers.
bool is_integer_keyword(const std::string& keyword);

// The formats of the thermo columns. Precedence as in LAMMPS: a column's own format (by
// 1-based position or keyword), then `line`, then `int` / `float`, then the defaults (step
// %10d, other integers %14d, reals %14.7g).
class ThermoFormats {
public:
  void set_line(const std::string& formats);  // one format per column, separated by blanks
  void set_int(const std::string& format);
  void set_float(const std::string& format);
  void set_column(int position, const std::string& format);  // 1-based
  void set_keyword(const std::string& keyword, const std::string& format);
  void reset();  // `format none`

  // The format of column `index` (0-based) that shows `keyword`.
  CellFormat for_column(std::size_t index, const std::string& keyword) const;
  // Throws polydem::Error when the formats do not fit the columns `keywords`: an integer format
  // (%d) for a real column would round its value (a kinetic energy of 1e-4 J printed as 0), and
  // `line` with more formats than there are columns was written for other columns.
  void check_columns(const std::vector<std::string>& keywords) const;

private:
  std::vector<CellFormat> line_;
  std::map<int, CellFormat> columns_;  // 1-based
  std::map<std::string, CellFormat> keywords_;
  std::vector<CellFormat> int_;    // empty or one
  std::vector<CellFormat> float_;  // empty or one
};

}  // namespace polydem
