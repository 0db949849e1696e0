#include "fluid/pore_forces.hpp"

#include "util/error.hpp"

namespace polydem {

// All serial: in a 1,000-grain cylinder step each loop is 10 to 25 us of work, and the rates
// (with the mesh's inversion check) as OpenMP loops made the pore section of a 2-thread step
// 12% slower than serial (0.87-0.88 s against 0.76-0.79 s for 6,000 steps, 2026-12-16).

namespace {

// The gradient's arrays as plain pointers: the loops below run over 2,142 rows of mostly three
// entries (1,761 of the rows of the 1,000-grain benchmark), so that what a row costs besides its
// entries (the vectors' pointers read again at every row by the loops through g) was a third of
// these loops' instructions.
struct Rows {
  const int* row_begin;
  const int* particle;
  const Vec2* d_position;
  const double* d_angle;
  std::size_t walls;
  const int* wall_pore;
  const int* wall_side;
  const double* d_wall;
  explicit Rows(const VolumeGradient& g)
      : row_begin(g.row_begin.data()),
        particle(g.particle.data()),
        d_position(g.d_position.data()),
        d_angle(g.d_angle.data()),
        walls(g.wall_side.size()),
        wall_pore(g.wall_pore.data()),
        wall_side(g.wall_side.data()),
        d_wall(g.d_wall.data()) {
    if (g.wall_pore.size() != walls)
      throw Error("internal: a volume gradient without its wall entries' pores");
  }
};

// The particles' part of dV_i/dt of row i, its entries in order from 0 (every loop of a row,
// also the unrolled one for three entries, adds the same terms in the same order: the same
// bits). The walls' terms follow it (add_wall_rates), as they followed the particles' in the
// row's loop: the same sum.
inline double row_rate(const Rows& g, const Vec2* velocity, const double* omega, std::size_t i) {
  const int begin = g.row_begin[i], end = g.row_begin[i + 1];
  auto term = [&](int k) {
    const int p = g.particle[k];
    return dot(g.d_position[k], velocity[p]) + g.d_angle[k] * omega[p];
  };
  double sum = 0.0;
  if (end - begin == 3) {
    sum += term(begin);
    sum += term(begin + 1);
    sum += term(begin + 2);
  } else {
    for (int k = begin; k < end; ++k) sum += term(k);
  }
  return sum;
}

// rate[i] += the walls' terms of row i, in the order of the entries. A loop of its own: tested
// in every row, the walls of a row (none in most) were a branch the predictor missed.
inline void add_wall_rates(const Rows& g, const std::array<double, kWallCount>& wall_velocity,
                           double* rate) {
  for (std::size_t k = 0; k < g.walls; ++k)
    rate[g.wall_pore[k]] += g.d_wall[k] * wall_velocity[g.wall_side[k]];
}

// force[p] += u dV_i/dx_p and torque[p] += u dV_i/dtheta_p over row i.
inline void add_row_forces(const Rows& g, std::size_t i, double u, Vec2* force, double* torque) {
  const int begin = g.row_begin[i], end = g.row_begin[i + 1];
  auto add = [&](int k) {
    const int p = g.particle[k];
    force[p] += u * g.d_position[k];
    torque[p] += u * g.d_angle[k];
  };
  if (end - begin == 3) {
    add(begin);
    add(begin + 1);
    add(begin + 2);
  } else {
    for (int k = begin; k < end; ++k) add(k);
  }
}

}  // namespace

void volume_rates(const VolumeGradient& g, const Particles& particles, const Walls& walls,
                  std::vector<double>& rate) {
  rate.resize(g.pore_count());
  const Rows rows(g);
  const Vec2* velocity = particles.velocity.data();
  const double* omega = particles.omega.data();
  for (std::size_t i = 0; i < rate.size(); ++i) rate[i] = row_rate(rows, velocity, omega, i);
  add_wall_rates(rows, walls.velocity, rate.data());
}

// next first holds the rates (volume_rates' bits), then the volumes.
void advance_volumes(const VolumeGradient& g, const Particles& particles,
                     const std::array<double, kWallCount>& wall_velocity, double dt,
                     const std::vector<double>& volume, std::vector<double>& next) {
  if (&volume == &next) throw Error("internal: advance_volumes into its own volumes");
  const std::size_t n = g.pore_count();
  next.resize(n);
  const Rows rows(g);
  const Vec2* velocity = particles.velocity.data();
  const double* omega = particles.omega.data();
  double* out = next.data();
  for (std::size_t i = 0; i < n; ++i) out[i] = row_rate(rows, velocity, omega, i);
  add_wall_rates(rows, wall_velocity, out);
  const double* v = volume.data();
  for (std::size_t i = 0; i < n; ++i) out[i] = v[i] + dt * out[i];
}

void add_pressure_forces(const VolumeGradient& g, const std::vector<double>& pressure, Vec2* force,
                         double* torque) {
  const std::size_t pores = g.pore_count();
  const Rows rows(g);
  for (std::size_t i = 0; i < pores; ++i) add_row_forces(rows, i, pressure[i], force, torque);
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
  const Rows rows(g);
  const double* u_of = pressure.data();
  const double* s_of = storage.data();
  for (std::size_t i = 0; i < pores; ++i) {
    const double u = u_of[i];
    add_row_forces(rows, i, u, force, torque);
    out.storage_pressure += s_of[i] * u;
    out.storage += s_of[i];
  }
  // The walls' sums in the order of the entries, as the rows' loop took them.
  for (std::size_t k = 0; k < rows.walls; ++k)
    out.wall[rows.wall_side[k]] += u_of[rows.wall_pore[k]] * rows.d_wall[k];
  return out;
}

}  // namespace polydem
