#include "fluid/pore_forces.hpp"

namespace polydem {

// All serial: in a 1,000-grain cylinder step each loop is 10 to 25 us of work, and the rates
// (with the mesh's inversion check) as OpenMP loops made the pore section of a 2-thread step
// 12% slower than serial (0.87-0.88 s against 0.76-0.79 s for 6,000 steps, 2026-12-16).

namespace {

// dV_i/dt of row i.
inline double row_rate(const VolumeGradient& g, const Particles& particles,
                       const std::array<double, kWallCount>& wall_velocity, std::size_t i) {
  double sum = 0.0;
  for (int k = g.row_begin[i]; k < g.row_begin[i + 1]; ++k) {
    const std::size_t p = static_cast<std::size_t>(g.particle[k]);
    sum += dot(g.d_position[k], particles.velocity[p]) + g.d_angle[k] * particles.omega[p];
  }
  for (int k = g.wall_begin[i]; k < g.wall_begin[i + 1]; ++k)
    sum += g.d_wall[k] * wall_velocity[g.wall_side[k]];
  return sum;
}

// force[p] += u dV_i/dx_p and torque[p] += u dV_i/dtheta_p over row i.
inline void add_row_forces(const VolumeGradient& g, std::size_t i, double u, Vec2* force,
                           double* torque) {
  for (int k = g.row_begin[i]; k < g.row_begin[i + 1]; ++k) {
    const std::size_t p = static_cast<std::size_t>(g.particle[k]);
    force[p] += u * g.d_position[k];
    torque[p] += u * g.d_angle[k];
  }
}

}  // namespace

void volume_rates(const VolumeGradient& g, const Particles& particles, const Walls& walls,
                  std::vector<double>& rate) {
  rate.resize(g.pore_count());
  for (std::size_t i = 0; i < rate.size(); ++i) rate[i] = row_rate(g, particles, walls.velocity, i);
}

void advance_volumes(const VolumeGradient& g, const Particles& particles,
                     const std::array<double, kWallCount>& wall_velocity, double dt,
                     const std::vector<double>& volume, std::vector<double>& next) {
  next.resize(g.pore_count());
  for (std::size_t i = 0; i < next.size(); ++i)
    next[i] = volume[i] + dt * row_rate(g, particles, wall_velocity, i);
}

void add_pressure_forces(const VolumeGradient& g, const std::vector<double>& pressure, Vec2* force,
                         double* torque) {
  const std::size_t pores = g.pore_count();
  for (std::size_t i = 0; i < pores; ++i) add_row_forces(g, i, pressure[i], force, torque);
}

std::array<double, kWallCount> wall_pressure_forces(const VolumeGradient& g,
                                                    const std::vector<double>& pressure) {
  std::array<double, kWallCount> out{};
  for (std::size_t i = 0; i < g.pore_count(); ++i)
    for (int k = g.wall_begin[i]; k < g.wall_begin[i + 1]; ++k)
      out[g.wall_side[k]] += pressure[i] * g.d_wall[k];
  return out;
}

PressureLoads add_pressure_loads(const VolumeGradient& g, const std::vector<double>& pressure,
                                 const std::vector<double>& storage, Vec2* force, double* torque) {
  PressureLoads out;
  const std::size_t pores = g.pore_count();
  for (std::size_t i = 0; i < pores; ++i) {
    const double u = pressure[i];
    add_row_forces(g, i, u, force, torque);
    for (int k = g.wall_begin[i]; k < g.wall_begin[i + 1]; ++k)
      out.wall[g.wall_side[k]] += u * g.d_wall[k];
    out.storage_pressure += storage[i] * u;
    out.storage += storage[i];
  }
  return out;
}

}  // namespace polydem
