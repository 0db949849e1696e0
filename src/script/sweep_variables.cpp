#include "script/sweep_variables.hpp"

#include <algorithm>
#include <set>

#include "util/error.hpp"

namespace polydem::script {

namespace {

bool is_sweep_style(VariableStyle style) {
  return style == VariableStyle::universe || style == VariableStyle::uloop;
}

std::vector<std::string> sweep_variable_names(const Variables& variables) {
  std::vector<std::string> names;
  for (const std::string& name : variables.names()) {
    if (is_sweep_style(variables.find(name)->style)) names.push_back(name);
  }
  return names;
}

long current_index(const Variable& variable) {
  if (variable.style == VariableStyle::uloop) return variable.loop_current - 1;
  return static_cast<long>(variable.position);
}

std::string partition_text(const Universe& universe) {
  return "partition " + std::to_string(universe.partition());
}

// Where a new universe/uloop variable with `count` values (`key`: sweep_key of them) starts: at
// the partition's first value when it begins a sweep (`begins` is then set; the universe checks
// that every partition defines it alike), else at the current value of the sweep it joins.
long first_index(const Variables& variables, Universe& universe, const std::string& name,
                 long count, const std::string& key, const char* style, bool& begins) {
  if (count < universe.partitions()) {
    throw Error(std::string(style) + " variable '" + name + "' has " + std::to_string(count) +
                " values for " + std::to_string(universe.partitions()) +
                " partitions: it needs at least one value per partition");
  }
  std::vector<std::string> sweep = sweep_variable_names(variables);
  begins = sweep.empty();
  if (begins)
    return universe.start_sweep({count, key, std::string(style) + " variable '" + name + "'"});
  const Variable& other = *variables.find(sweep.front());
  if (value_count(other) != count) {
    throw Error(std::string(style) + " variable '" + name + "' has " + std::to_string(count) +
                " values but '" + sweep.front() + "' has " + std::to_string(value_count(other)) +
                ": universe and uloop variables defined together move together and need the same"
                " number of values");
  }
  return current_index(other);
}

void report_first_value(Universe& universe, const std::string& name, const Variable& variable) {
  long index = current_index(variable);
  universe.report("Initial value " + std::to_string(index + 1) + " of " +
                  std::to_string(value_count(variable)) + " on " + partition_text(universe) + " (" +
                  name + " = " + value_text(variable, index) + ")");
}

void require_sweep_names(const Variables& variables, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const Variable* variable = variables.find(name);
    if (variable == nullptr) throw Error("undefined variable '" + name + "'");
    if (!is_sweep_style(variable->style)) {
      throw Error("next cannot mix universe or uloop variables with other styles ('" + name +
                  "' is " + style_name(variable->style) + " style)");
    }
  }
  for (const std::string& name : sweep_variable_names(variables)) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw Error(
          "next must name every universe and uloop variable, since they move together"
          " (missing '" +
          name + "')");
    }
  }
}

}  // namespace

void define_world(Variables& variables, const Universe& universe, const std::string& name,
                  const std::vector<std::string>& values) {
  if (variables.find(name) != nullptr) return;
  if (static_cast<long>(values.size()) != universe.partitions()) {
    throw Error("world variable '" + name + "' has " + std::to_string(values.size()) +
                " values for " + std::to_string(universe.partitions()) +
                " partitions: it needs exactly one value per partition");
  }
  variables.add_list(name, VariableStyle::world, values,
                     static_cast<std::size_t>(universe.partition()));
}

void define_universe(Variables& variables, Universe& universe, const std::string& name,
                     const std::vector<std::string>& values) {
  if (variables.find(name) != nullptr) return;
  if (values.empty()) throw Error("universe variable '" + name + "' needs at least one value");
  bool begins = false;
  long first = first_index(variables, universe, name, static_cast<long>(values.size()),
                           sweep_key(values), "universe", begins);
  variables.add_list(name, VariableStyle::universe, values, static_cast<std::size_t>(first));
  if (begins) report_first_value(universe, name, *variables.find(name));
}

void define_uloop(Variables& variables, Universe& universe, const std::string& name, long count,
                  bool pad) {
  if (variables.find(name) != nullptr) return;
  if (count < 1) throw Error("uloop variable '" + name + "' needs N >= 1");
  // Its values are 1..N: the key is of N (padding changes only how they are written).
  bool begins = false;
  long first = first_index(variables, universe, name, count,
                           sweep_key({"uloop", std::to_string(count)}), "uloop", begins);
  variables.add_uloop(name, count, first, pad);
  if (begins) report_first_value(universe, name, *variables.find(name));
}

bool names_sweep_variable(const Variables& variables, const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(), [&](const std::string& name) {
    const Variable* variable = variables.find(name);
    return variable != nullptr && is_sweep_style(variable->style);
  });
}

bool next_in_sweep(Variables& variables, Universe& universe,
                   const std::vector<std::string>& names) {
  require_sweep_names(variables, names);
  const std::string& name = names.front();
  const Variable first = *variables.find(name);  // a copy: moving may delete it
  long count = value_count(first);
  long index = universe.take_next([&](long taken) {
    if (taken >= count) {
      return "No value left via next on " + partition_text(universe) + ": all " +
             std::to_string(count) + " values of " + name + " are taken";
    }
    return "Increment via next: value " + std::to_string(taken + 1) + " of " +
           std::to_string(count) + " on " + partition_text(universe) + " (" + name + " = " +
           value_text(first, taken) + ")";
  });
  bool has_value = true;
  for (const std::string& moved : std::set<std::string>(names.begin(), names.end())) {
    has_value = variables.move_to(moved, index) && has_value;
  }
  return has_value;
}

}  // namespace polydem::script
