#include "io/restart_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "sim/laboratory.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {
constexpr double kRelativeTolerance = 1e-9;
}  // namespace

void refuse(const RestartGroup& g, const ValueCheck& check) {
  if (check) g.fail(check->field, check->message);
}

bool read_flag(const RestartGroup& g, const std::string& name) {
  const std::int64_t flag = g.get_integer(name);
  if (flag != 0 && flag != 1) g.fail(name, "must be 0 or 1 (got " + std::to_string(flag) + ")");
  return flag == 1;
}

PipeModel read_pipe_model(const RestartGroup& g, const std::string& name) {
  const std::string word = g.get_string(name);
  if (word == "throat") return PipeModel::kThroat;
  if (word == "uniform") return PipeModel::kUniform;
  g.fail(name, "must be 'uniform' or 'throat' (got '" + word + "')");
  return PipeModel::kUniform;
}

void check_water_settings(const RestartGroup& g, const std::string& field,
                          const PoreNetworkSettings& settings) {
  double value = 0.0;
  if (const SettingRange* bad = water_setting_out_of_range(settings, &value))
    g.fail(field, range_text(*bad) + " (got " + value_text(value) + ")");
  const std::string amount = water_amount_problem(settings.kw, settings.u0, "u0");
  if (!amount.empty()) g.fail(field, amount);
}

void require_finite(const RestartGroup& g, const std::string& name,
                    const std::vector<double>& values) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      g.fail(name, "value " + std::to_string(k + 1) + " is not a finite number (" +
                       value_text(values[k]) + ")");
}

void require_unique_names(const RestartGroup& g, const std::vector<std::string>& names,
                          const std::string& what) {
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end()) g.fail("name", "two " + what + "s are named '" + *twice + "'");
}

bool agrees(double value, double expected) {
  return std::isfinite(expected) &&
         std::fabs(value - expected) <= kRelativeTolerance * std::fabs(expected);
}

void check_stored_shape(const RestartGroup& g, const Shape& stored) {
  const std::string who = "shape '" + stored.name + "'";
  for (const Vec2& v : stored.vertices)
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      g.fail("vertices", who + ": a vertex is not a finite number");
  Shape made;
  try {
    made = make_shape(stored.name, stored.vertices);
  } catch (const Error& e) {
    g.fail("vertices", e.what());
  }
  const double size = made.radius;
  for (std::size_t k = 0; k < stored.vertices.size(); ++k)
    if (norm(made.vertices[k] - stored.vertices[k]) > kRelativeTolerance * size)
      g.fail("vertices", who +
                             ": the vertices are not counter-clockwise around their centroid "
                             "(the body frame a restart stores)");
  const struct {
    const char* field;
    double value, expected;
  } derived[] = {{"area", stored.area, made.area},
                 {"polar_moment", stored.polar_moment, made.polar_moment},
                 {"radius", stored.radius, made.radius},
                 {"min_width", stored.min_width, made.min_width}};
  for (const auto& d : derived)
    if (!agrees(d.value, d.expected)) {
      std::ostringstream os;
      os << who << ": " << d.field << " " << value_text(d.value)
         << " disagrees with the shape's vertices (" << d.expected << ")";
      g.fail(d.field, os.str());
    }
}

void check_skin(const RestartGroup& g, double skin) {
  if (!(skin >= 0.0) || !std::isfinite(skin))
    g.fail("neighbor_skin", "must be 0 or positive and finite (got " + value_text(skin) + ")");
  const RestartGroup shapes = g.root().group("shapes");
  const std::vector<double> radius = shapes.read_doubles("radius", 1);
  double largest = 0.0;
  for (double r : radius) largest = std::max(largest, r);
  if (skin > 2.0 * largest && !radius.empty()) {
    std::ostringstream os;
    os << "the skin " << skin << " m is more than twice the largest bounding radius " << largest
       << " m of the shapes";
    g.fail("neighbor_skin", os.str());
  }
}

}  // namespace polydem
