#pragma once
// The two uses of the volume gradient G = dV/dq (fluid/pore_geometry.hpp): the rate form of the
// pore volumes, dV_i/dt = sum_q G_iq qdot_q, and the pressure forces, Q_q = sum_i G_iq u_i (on a
// particle: force and torque; on a wall: the force along its axis). The same G in both makes the
// water's power sum_i u_i dV_i/dt equal to the work rate sum_q Q_q qdot_q of the forces on
// grains and walls (manual/physics.md, Rate form and forces, writes dV/dt = -B v, forces B^T u with
// the sign that makes this balance; B = -G).
#include <array>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "fluid/pore_geometry.hpp"

namespace polydem {

// dV_i/dt (m^3/s) for every pore from the particles' velocity and spin and the walls' velocity.
void volume_rates(const VolumeGradient& g, const Particles& particles, const Walls& walls,
                  std::vector<double>& rate);
// next[i] = volume[i] + dt dV_i/dt, the same bits as from volume_rates with walls moving at
// wall_velocity (one array fewer to pass over in every step). next and volume are two vectors.
void advance_volumes(const VolumeGradient& g, const Particles& particles,
                     const std::array<double, kWallCount>& wall_velocity, double dt,
                     const std::vector<double>& volume, std::vector<double>& next);

// Adds the pressure force and torque of the pores, pressure[i] (Pa) in pore i, to every particle
// (force and torque by storage index): force[p] += pressure_i dV_i/dx_p and
// torque[p] += pressure_i dV_i/dtheta_p for the pores i in increasing order. Serial: a scatter
// along the rows (one pass over the gradient; a thread split would change the order of the
// sums). Starting from zero, each particle's force is the sum in pore order of its terms, the
// same bits whatever the storage order.
void add_pressure_forces(const VolumeGradient& g, const std::vector<double>& pressure, Vec2* force,
                         double* torque);

// Force of the water on each wall along its axis (+x for left and right, +y for bottom and top),
// N: sum_i pressure_i dV_i/d(wall position). A uniform u pushes each wall outwards with u times
// its wet length (the wall line minus the solid on it) times t.
std::array<double, kWallCount> wall_pressure_forces(const VolumeGradient& g,
                                                    const std::vector<double>& pressure);

// The pressure loads of one state in one pass over the pores (the step's reading of the
// network): add_pressure_forces on the particles, wall_pressure_forces on the walls, and the
// sums sum_i storage_i u_i and sum_i storage_i, each sum in the same order (the same bits) as
// the separate functions and PoreNetwork's mean_pressure and storage_volume.
struct PressureLoads {
  std::array<double, kWallCount> wall{};  // N
  double storage_pressure = 0.0;          // sum_i S_i u_i, m^3 Pa
  double storage = 0.0;                   // sum_i S_i, m^3
};
PressureLoads add_pressure_loads(const VolumeGradient& g, const std::vector<double>& pressure,
                                 const std::vector<double>& storage, Vec2* force, double* torque);

}  // namespace polydem
