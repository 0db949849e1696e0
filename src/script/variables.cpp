#include "script/variables.hpp"

#include <cctype>
#include <cstdio>

#include "util/error.hpp"

namespace polydem::script {

namespace {

void require_valid_name(const std::string& name) {
  if (!is_valid_variable_name(name)) {
    throw Error("invalid variable name '" + name + "': use letters, digits and underscores");
  }
}

// The digits of the largest value, for `pad`: as many as the last value has.
int pad_width(long last) { return static_cast<int>(std::to_string(last).size()); }

std::string integer_text(long value, int pad) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%0*ld", pad, value);
  return buffer;
}

bool is_counted(VariableStyle style) {
  return style == VariableStyle::loop || style == VariableStyle::uloop;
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
    case VariableStyle::world:
      return "world";
    case VariableStyle::universe:
      return "universe";
    case VariableStyle::uloop:
      return "uloop";
  }
  return "?";
}

std::string current_text(const Variable& variable) {
  if (is_counted(variable.style)) return integer_text(variable.loop_current, variable.pad);
  if (variable.style == VariableStyle::equal || variable.style == VariableStyle::string) {
    return variable.words.at(0);
  }
  return variable.words.at(variable.position);
}

std::string value_text(const Variable& variable, long index) {
  if (variable.style == VariableStyle::uloop) return integer_text(index + 1, variable.pad);
  return variable.words.at(static_cast<std::size_t>(index));
}

long value_count(const Variable& variable) {
  if (variable.style == VariableStyle::uloop) return variable.loop_last;
  return static_cast<long>(variable.words.size());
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

bool Variables::add_loop(const std::string& name, long first, long last, bool pad) {
  require_valid_name(name);
  if (first > last) {
    throw Error("loop variable '" + name + "' goes from " + std::to_string(first) + " to " +
                std::to_string(last) + ": the first value must not exceed the last");
  }
  if (variables_.count(name) != 0) return false;
  Variable loop{VariableStyle::loop, {}};
  loop.loop_current = first;
  loop.loop_last = last;
  loop.pad = pad ? pad_width(last) : 0;
  variables_[name] = loop;
  return true;
}

bool Variables::add_list(const std::string& name, VariableStyle style,
                         const std::vector<std::string>& values, std::size_t position) {
  require_valid_name(name);
  if (values.empty()) {
    throw Error(std::string(style_name(style)) + " variable '" + name +
                "' needs at least one value");
  }
  if (position >= values.size()) {
    throw Error(std::string(style_name(style)) + " variable '" + name + "' has " +
                std::to_string(values.size()) + " values: it has no value " +
                std::to_string(position + 1));
  }
  if (variables_.count(name) != 0) return false;
  Variable list{style, values};
  list.position = position;
  variables_[name] = list;
  return true;
}

bool Variables::add_uloop(const std::string& name, long count, long position, bool pad) {
  require_valid_name(name);
  if (count < 1) throw Error("uloop variable '" + name + "' needs N >= 1");
  if (position < 0 || position >= count) {
    throw Error("uloop variable '" + name + "' has " + std::to_string(count) +
                " values: it has no value " + std::to_string(position + 1));
  }
  if (variables_.count(name) != 0) return false;
  Variable uloop{VariableStyle::uloop, {}};
  uloop.loop_current = position + 1;
  uloop.loop_last = count;
  uloop.pad = pad ? pad_width(count) : 0;
  variables_[name] = uloop;
  return true;
}

bool Variables::move_to(const std::string& name, long index) {
  auto found = variables_.find(name);
  if (found == variables_.end()) throw Error("undefined variable '" + name + "'");
  Variable& variable = found->second;
  if (variable.style != VariableStyle::universe && variable.style != VariableStyle::uloop) {
    throw Error("variable '" + name + "' is " + style_name(variable.style) +
                " style, not universe or uloop");
  }
  if (index < 0 || index >= value_count(variable)) {
    variables_.erase(found);
    return false;
  }
  if (variable.style == VariableStyle::uloop) {
    variable.loop_current = index + 1;
  } else {
    variable.position = static_cast<std::size_t>(index);
  }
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
                " style; only index, loop, universe and uloop variables have a next value");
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
