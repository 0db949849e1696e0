#include "script/variables.hpp"

#include <cctype>

#include "util/error.hpp"

namespace polydem::script {

namespace {

void require_valid_name(const std::string& name) {
  if (!is_valid_variable_name(name)) {
    throw Error("invalid variable name '" + name + "': use letters, digits and underscores");
  }
}

}  // namespace

const char* style_name(VariableStyle style) {
  switch (style) {
    case VariableStyle::equal:
      return "equal";
    case VariableStyle::string:
      return "string";
    case VariableStyle::index:
      return "index";
    case VariableStyle::loop:
      return "loop";
  }
  return "?";
}

std::string current_text(const Variable& variable) {
  if (variable.style == VariableStyle::loop) return std::to_string(variable.loop_current);
  if (variable.style == VariableStyle::index) return variable.words.at(variable.position);
  return variable.words.at(0);
}

bool is_valid_variable_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

void Variables::set_replaceable(const std::string& name, Variable variable) {
  require_valid_name(name);
  auto existing = variables_.find(name);
  if (existing != variables_.end() && existing->second.style != VariableStyle::equal &&
      existing->second.style != VariableStyle::string) {
    throw Error("variable '" + name + "' exists as " + style_name(existing->second.style) +
                " style and cannot be redefined as " + style_name(variable.style));
  }
  variables_[name] = std::move(variable);
}

void Variables::set_equal(const std::string& name, const std::string& formula) {
  set_replaceable(name, Variable{VariableStyle::equal, {formula}});
}

void Variables::set_string(const std::string& name, const std::string& text) {
  set_replaceable(name, Variable{VariableStyle::string, {text}});
}

bool Variables::add_index(const std::string& name, const std::vector<std::string>& values) {
  require_valid_name(name);
  if (values.empty()) throw Error("index variable '" + name + "' needs at least one value");
  if (variables_.count(name) != 0) return false;
  variables_[name] = Variable{VariableStyle::index, values};
  return true;
}

bool Variables::add_loop(const std::string& name, long first, long last) {
  require_valid_name(name);
  if (first > last) {
    throw Error("loop variable '" + name + "' goes from " + std::to_string(first) + " to " +
                std::to_string(last) + ": the first value must not exceed the last");
  }
  if (variables_.count(name) != 0) return false;
  Variable loop{VariableStyle::loop, {}};
  loop.loop_current = first;
  loop.loop_last = last;
  variables_[name] = loop;
  return true;
}

bool Variables::advance(const std::string& name) {
  auto found = variables_.find(name);
  if (found == variables_.end()) throw Error("undefined variable '" + name + "'");
  Variable& variable = found->second;
  bool has_next = false;
  if (variable.style == VariableStyle::index) {
    has_next = variable.position + 1 < variable.words.size();
    if (has_next) ++variable.position;
  } else if (variable.style == VariableStyle::loop) {
    has_next = variable.loop_current < variable.loop_last;
    if (has_next) ++variable.loop_current;
  } else {
    throw Error("variable '" + name + "' is " + style_name(variable.style) +
                " style; only index and loop variables have a next value");
  }
  if (!has_next) variables_.erase(found);
  return has_next;
}

void Variables::remove(const std::string& name) { variables_.erase(name); }

const Variable* Variables::find(const std::string& name) const {
  auto found = variables_.find(name);
  return found == variables_.end() ? nullptr : &found->second;
}

std::vector<std::string> Variables::names() const {
  std::vector<std::string> names;
  for (const auto& entry : variables_) names.push_back(entry.first);
  return names;
}

}  // namespace polydem::script
