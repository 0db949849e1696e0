#include "fluid/pore_forces.hpp"

#include "util/parallel.hpp"

namespace polydem {

// Both loops write one slot per pore or per particle, each a sum in a fixed order: the result
// does not depend on the number of threads.

void volume_rates(const VolumeGradient& g, const Particles& particles, const Walls& walls,
                  std::vector<double>& rate) {
  const std::size_t pores = g.pore_count();
  rate.resize(pores);
  const long count = static_cast<long>(pores);
#pragma omp parallel for schedule(static) if (count > kParallelThreshold)
  for (long row = 0; row < count; ++row) {
    const auto i = static_cast<std::size_t>(row);
    double sum = 0.0;
    for (int k = g.row_begin[i]; k < g.row_begin[i + 1]; ++k) {
      const std::size_t p = static_cast<std::size_t>(g.particle[k]);
      sum += dot(g.d_position[k], particles.velocity[p]) + g.d_angle[k] * particles.omega[p];
    }
    for (int k = g.wall_begin[i]; k < g.wall_begin[i + 1]; ++k)
      sum += g.d_wall[k] * walls.velocity[g.wall_side[k]];
    rate[i] = sum;
  }
}

void add_pressure_forces(const VolumeGradient& g, const std::vector<double>& pressure,
                         std::size_t begin, std::size_t end, Vec2* force, double* torque) {
  const long first = static_cast<long>(begin), last = static_cast<long>(end);
#pragma omp parallel for schedule(static) if (last - first > kParallelThreshold)
  for (long column = first; column < last; ++column) {
    const auto p = static_cast<std::size_t>(column);
    Vec2 f;
    double t = 0.0;
    for (int k = g.column_begin[p]; k < g.column_begin[p + 1]; ++k) {
      const double u = pressure[static_cast<std::size_t>(g.column_pore[k])];
      f += u * g.column_d_position[k];
      t += u * g.column_d_angle[k];
    }
    force[p] += f;
    torque[p] += t;
  }
}

std::array<double, kWallCount> wall_pressure_forces(const VolumeGradient& g,
                                                    const std::vector<double>& pressure) {
  std::array<double, kWallCount> out{};
  for (std::size_t i = 0; i < g.pore_count(); ++i)
    for (int k = g.wall_begin[i]; k < g.wall_begin[i + 1]; ++k)
      out[g.wall_side[k]] += pressure[i] * g.d_wall[k];
  return out;
}

}  // namespace polydem
