#include "io/thermo_writer.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "analysis/thermo.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/suggest.hpp"

namespace polydem {

namespace {

bool is_variable_column(const std::string& keyword) {
  if (keyword.size() < 3 || keyword.compare(0, 2, "v_") != 0) return false;
  return std::all_of(keyword.begin() + 2, keyword.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

void check_keyword(const std::string& keyword) {
  if (is_variable_column(keyword)) return;
  const std::vector<std::string> known = thermo_keywords();
  if (std::find(known.begin(), known.end(), keyword) != known.end()) return;
  throw Error("unknown thermo keyword '" + keyword + "'" +
              available_words(keyword, thermo_column_names()));
}

std::string run_stage(const Simulation& sim) { return sim.stage() ? sim.stage()->name() : "run"; }

}  // namespace

std::vector<std::string> thermo_column_names() {
  std::vector<std::string> names = thermo_keywords();
  names.push_back("v_NAME");
  return names;
}

ThermoWriter::ThermoWriter() : Writer(kId), keywords_{"step", "time", "ke", "ncontacts"} {}

void ThermoWriter::set_keywords(std::vector<std::string> keywords) {
  if (keywords.empty()) throw Error("thermo_style custom needs at least one keyword");
  for (auto k = keywords.begin(); k != keywords.end(); ++k) {
    check_keyword(*k);
    if (std::find(keywords.begin(), k, *k) != k)
      throw Error("thermo keyword '" + *k + "' given twice");
  }
  keywords_ = std::move(keywords);
}

void ThermoWriter::set_table(const std::string& path) {
  table_.reset();
  if (path == "none") return;
  table_ = std::make_unique<ThermoTable>(path);
}

void ThermoWriter::continue_table(const std::string& path, const Simulation& sim) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    set_table(path);
    return;
  }
  auto table = std::make_unique<ThermoTable>(path, sim.step(), ThermoTable::Continued{});
  for (const std::string& column : table->columns()) {
    try {
      check_keyword(column);
    } catch (const Error& error) {
      throw Error("cannot continue thermo table '" + path + "': its column " + error.what());
    }
  }
  table_ = std::move(table);
}

bool ThermoWriter::table_keeps_other_columns() const {
  return table_ && table_->has_columns() && table_->columns() != keywords_;
}

std::string ThermoWriter::header() const {
  std::string line;
  for (std::size_t k = 0; k < keywords_.size(); ++k) {
    const int width = formats_.for_column(k, keywords_[k]).width();
    if (!line.empty()) line += ' ';
    if (static_cast<int>(keywords_[k].size()) < width)
      line.append(width - keywords_[k].size(), ' ');
    line += keywords_[k];
  }
  return line;
}

double ThermoWriter::value(const Simulation& sim, const std::string& keyword) {
  const auto cached = row_values_.find(keyword);
  if (cached != row_values_.end()) return cached->second;
  double v = 0.0;
  if (is_variable_column(keyword)) {
    if (!variables_) throw Error("thermo keyword '" + keyword + "': no variables here");
    v = variables_->value(keyword.substr(2));
  } else if (!thermo_value(sim, keyword, v)) {
    check_keyword(keyword);  // throws with the list of keywords
  }
  row_values_[keyword] = v;
  return v;
}

std::string ThermoWriter::row(const Simulation& sim) {
  row_values_.clear();
  std::string line;
  for (std::size_t k = 0; k < keywords_.size(); ++k) {
    if (!line.empty()) line += ' ';
    line += formats_.for_column(k, keywords_[k]).format(value(sim, keywords_[k]));
  }
  return line;
}

void ThermoWriter::write_row(const Simulation& sim) {
  if (last_written_ == sim.step()) return;
  const std::string text = row(sim);
  last_written_ = sim.step();
  interval_.mark_written(sim);
  sim.log().line(text);
  if (table_) {
    try {
      table_->write_row(
          sim.step(), keywords_, [&](const std::string& k) { return value(sim, k); },
          run_stage(sim), flush_);
    } catch (const Error&) {
      table_.reset();  // reported once; the run stops with the error
      throw;
    }
  }
  if (flush_) sim.log().flush();
}

void ThermoWriter::start_of_run(const Simulation& sim) {
  formats_.check_columns(keywords_);
  if (variables_)
    for (const std::string& k : keywords_)
      if (is_variable_column(k)) variables_->check(k.substr(2));
  sim.log().line(header());
  // The first row of every run goes to the screen and the log, as in LAMMPS; the table has
  // each step once (ThermoTable).
  last_written_ = -1;
  write_row(sim);
}

bool ThermoWriter::due(const Simulation& sim, bool last) const {
  return last || interval_.due(sim);
}

void ThermoWriter::after_step(const Simulation& sim, bool last) {
  if (due(sim, last)) write_row(sim);
}

void ThermoWriter::end_of_run(const Simulation& sim) {
  if (table_) {
    try {
      table_->flush();
    } catch (const Error&) {
      table_.reset();
      throw;
    }
  }
  sim.log().flush();
}

ThermoWriter& thermo_writer(Simulation& sim) {
  if (auto* w = dynamic_cast<ThermoWriter*>(sim.find_writer(ThermoWriter::kId))) return *w;
  sim.add_writer(std::make_unique<ThermoWriter>());
  return *dynamic_cast<ThermoWriter*>(sim.find_writer(ThermoWriter::kId));
}

}  // namespace polydem
