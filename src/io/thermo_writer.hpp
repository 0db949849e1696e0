#pragma once
// Thermo output (LAMMPS look): at the start of every run a header line with the keyword names,
// then a row of values every `every` steps and at the last step of the run. Optionally the
// same rows go to a plain table file (header of keyword names, then numbers) that tools/ read.
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "sim/component.hpp"

namespace polydem {

class ThermoWriter : public Writer {
public:
  static constexpr const char* kId = "thermo";
  ThermoWriter();

  void set_every(long every) { every_ = every; }
  long every() const { return every_; }
  // Throws polydem::Error naming an unknown keyword.
  void set_keywords(std::vector<std::string> keywords);
  const std::vector<std::string>& keywords() const { return keywords_; }
  // Plain-table copy of the rows; "none" stops it. The file is truncated here; its header is
  // written once, then the rows of every following run.
  void set_table(const std::string& path);

  std::string header() const;
  std::string row(const class Simulation& sim) const;

  void start_of_run(const Simulation& sim) override;
  void after_step(const Simulation& sim, bool last) override;

private:
  void write_row(const Simulation& sim);
  long every_ = 0;
  long last_written_ = -1;
  std::vector<std::string> keywords_;
  std::unique_ptr<std::ofstream> table_;
  bool table_header_written_ = false;
};

// The simulation's thermo writer, created with the defaults on first use.
ThermoWriter& thermo_writer(Simulation& sim);

}  // namespace polydem
