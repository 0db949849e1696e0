#pragma once
// The four rigid walls of a biaxial box: left and right (lines x = const), bottom and top
// (lines y = const). Walls translate along their normal but do not rotate; a particle meets a
// wall through the same overlap law as two particles (the wall is a solid half-plane).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "boundary/boundary.hpp"
#include "core/particles.hpp"
#include "physics/contact_law.hpp"
#include "physics/material.hpp"

namespace polydem {

struct Walls final : Boundary {
  bool active = false;
  std::array<double, kWallCount> position{};  // x of left/right, y of bottom/top (m)
  std::array<double, kWallCount> velocity{};  // along x (left/right) or y (bottom/top), m/s
  // Wall contact properties; a negative value takes the particle material's value.
  double kn = -1.0;
  double ks = -1.0;
  double friction = -1.0;

  // Last evaluation: force exerted by the particles on each wall (N) and contacts per wall.
  std::array<Vec2, kWallCount> force{};
  std::array<int, kWallCount> contacts{};
  // The part of each wall's normal force that its contacts' dashpots carry (N, compressive > 0;
  // 0 without viscous damping): the rest is the springs'.
  std::array<double, kWallCount> dashpot{};
  // Force of the pore water on each wall along its axis (+x left/right, +y bottom/top), N: set
  // by the pore network of the cylinder method after each step, 0 without one.
  std::array<double, kWallCount> water{};

  static Vec2 inward_normal(int side);
  Vec2 point(int side) const;     // a point on the wall line
  double length(int side) const;  // length of the wall between its neighbours (m)
  double width() const { return position[kRight] - position[kLeft]; }
  double height() const { return position[kTop] - position[kBottom]; }
  double area() const { return width() * height(); }
  // A particle of bounding radius r at x can touch a wall (the walls' inside is x0 < x < x1,
  // y0 < y < y1); most particles are further than r from every wall.
  bool within_reach(Vec2 x, double r) const override {
    return !(x.x - position[kLeft] >= r && position[kRight] - x.x >= r &&
             x.y - position[kBottom] >= r && position[kTop] - x.y >= r);
  }
  // The homogeneous deformation the walls impose (physics/damping.hpp): the box centre, its
  // velocity and the strain rates (v_right - v_left) / W and (v_top - v_bottom) / H. At rest
  // when the walls are not active.
  VelocityField imposed_field() const override;
  // Compressive normal stress of the contacts on a wall: normal force / (length * thickness),
  // Pa (the effective stress on the wall).
  double stress(int side, double thickness) const;
  // The springs' part of it: stress minus the dashpots' (the servo's measure under viscous
  // damping, boundary/servo.hpp).
  double spring_stress(int side, double thickness) const {
    return stress(side, thickness) - dashpot[side] / (length(side) * thickness);
  }
  // Compressive stress of the pore water on a wall, and of both together (the total stress).
  double water_stress(int side, double thickness) const;
  double total_stress(int side, double thickness) const {
    return stress(side, thickness) + water_stress(side, thickness);
  }
  void move(double dt) override;

  // ---- the Boundary interface (boundary/boundary.hpp) ----
  const char* kind() const override { return "walls"; }
  std::unique_ptr<Boundary> clone() const override { return std::make_unique<Walls>(*this); }
  bool present() const override { return active; }
  double extent(int axis) const override { return axis == 0 ? width() : height(); }
  std::array<double, kWallCount> bounds() const override { return position; }
  bool contains(Vec2 x) const override;
  std::string describe() const override;
  double axis_stress(int axis, double thickness) const override;
  double axis_spring_stress(int axis, double thickness) const override;
  double axis_total_stress(int axis, double thickness) const override;
  int axis_contacts(int axis) const override;
  Vec2 face_force(int side) const override { return force[side]; }
  int face_contacts(int side) const override { return contacts[side]; }
  double face_length(int axis) const override { return axis == 0 ? height() : width(); }
  void set_outward_speed(int axis, double outward_speed) override;
  std::array<double, kWallCount> face_velocities() const override { return velocity; }
  void set_face_velocities(const std::array<double, kWallCount>& v) override { velocity = v; }
  double extent_after(int axis, double dt) const override;
  void particle_contacts(const Particles& p, std::size_t i, const std::vector<Material>& materials,
                         const ContactSettings& settings, const VelocityField& field, double dt,
                         bool update_history, double* history, Vec2& force, double& torque,
                         std::vector<WallContact>& out, WallForceStats& stats) const override;
  double normal_stiffness() const override { return kn; }
  void collect_contacts() override;
  void set_term_forces(const std::array<double, kWallCount>& force) override { water = force; }
};

// The contacts of particle i with the walls, at the walls' current positions: adds their
// forces to (force, torque), advances the particle's four histories history[0..3] (when
// update_history; a wall it does not touch gets 0), appends one WallContact per touching wall,
// in side order, to `out`, and updates `stats` (the first deepest, as a serial loop would).
// Reads the walls only, so different particles can be done on different threads. `field` is
// walls.imposed_field(), for a dashpot in the relative frame.
void particle_wall_contacts(const Particles& p, std::size_t i,
                            const std::vector<Material>& materials, const ContactSettings& settings,
                            const VelocityField& field, double dt, bool update_history,
                            const Walls& walls, double* history, Vec2& force, double& torque,
                            std::vector<WallContact>& out, WallForceStats& stats);

// Sets the wall forces and contact counts from walls.touching, summed in its order.
void collect_wall_forces(Walls& walls);

inline void Walls::particle_contacts(const Particles& p, std::size_t i,
                                     const std::vector<Material>& materials,
                                     const ContactSettings& settings, const VelocityField& field,
                                     double dt, bool update_history, double* history, Vec2& force,
                                     double& torque, std::vector<WallContact>& out,
                                     WallForceStats& stats) const {
  particle_wall_contacts(p, i, materials, settings, field, dt, update_history, *this, history,
                         force, torque, out, stats);
}

}  // namespace polydem
