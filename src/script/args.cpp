#include "script/args.hpp"

#include <algorithm>

#include "script/numbers.hpp"
#include "util/error.hpp"
#include "util/suggest.hpp"

namespace polydem::script {

namespace {

std::string plural(long count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

}  // namespace

double parse_number(const std::string& word, const std::string& what) {
  std::optional<double> value = read_number(word);
  if (!value) throw Error("expected a number for '" + what + "', got '" + word + "'");
  return *value;
}

long parse_integer(const std::string& word, const std::string& what) {
  std::optional<long> value = read_integer(word);
  if (!value) throw Error("expected an integer for '" + what + "', got '" + word + "'");
  return *value;
}

void require_args(const Args& args, std::size_t count, const std::string& usage) {
  if (args.size() < count) {
    throw Error("expected " + plural(static_cast<long>(count), "argument") + ": " + usage);
  }
}

void require_at_most_args(const Args& args, std::size_t count, const std::string& usage) {
  if (args.size() > count) {
    throw Error("unexpected argument '" + args[count] + "' (at most " +
                plural(static_cast<long>(count), "argument") + "): " + usage);
  }
}

bool parse_yes_no(const std::string& word, const std::string& what) {
  if (word == "yes") return true;
  if (word == "no") return false;
  throw Error("expected yes or no for '" + what + "', got '" + word + "'");
}

Keywords::Keywords(const Args& args, std::size_t from, std::initializer_list<KeywordSpec> spec) {
  auto find_spec = [&](const std::string& word) {
    return std::find_if(spec.begin(), spec.end(),
                        [&](const KeywordSpec& keyword) { return keyword.name == word; });
  };
  std::size_t pos = from;
  while (pos < args.size()) {
    const std::string& name = args[pos];
    auto keyword = find_spec(name);
    if (keyword == spec.end()) {
      std::vector<std::string> names;
      for (const KeywordSpec& known : spec) names.push_back(known.name);
      throw Error("unknown keyword '" + name + "'" + available_words(name, names));
    }
    if (found_.count(name) != 0) throw Error("keyword '" + name + "' given twice");
    ++pos;
    std::vector<std::string> values;
    if (keyword->values == kVariadic) {
      while (pos < args.size() && find_spec(args[pos]) == spec.end()) values.push_back(args[pos++]);
      if (values.empty()) throw Error("keyword '" + name + "' needs at least 1 value");
    } else if (keyword->values < 0) {
      throw Error("keyword '" + name + "' has an invalid value count in its command's spec");
    } else {
      std::size_t count = static_cast<std::size_t>(keyword->values);
      if (args.size() - pos < count) {
        throw Error("keyword '" + name + "' needs " + plural(keyword->values, "value"));
      }
      values.assign(args.begin() + static_cast<long>(pos),
                    args.begin() + static_cast<long>(pos + count));
      pos += count;
    }
    found_[name] = std::move(values);
  }
}

bool Keywords::has(const std::string& name) const { return found_.count(name) != 0; }

const std::vector<std::string>& Keywords::values(const std::string& name) const {
  auto found = found_.find(name);
  if (found == found_.end()) throw Error("missing keyword '" + name + "'");
  return found->second;
}

std::string Keywords::word(const std::string& name, const std::string& fallback) const {
  if (!has(name)) return fallback;
  const std::vector<std::string>& given = values(name);
  if (given.empty()) throw Error("keyword '" + name + "' takes no value");
  return given.front();
}

double Keywords::number(const std::string& name, double fallback) const {
  return has(name) ? parse_number(word(name, ""), name) : fallback;
}

long Keywords::integer(const std::string& name, long fallback) const {
  return has(name) ? parse_integer(word(name, ""), name) : fallback;
}

}  // namespace polydem::script
