#pragma once
// Gravity as a force term (sim/force_term.hpp): the body force m g on every particle, added to
// its sum before the contacts. `gravity GX GY` installs it (Simulation::set_gravity), and
// `gravity 0 0` removes it.
#include "sim/force_term.hpp"

namespace polydem {

class Gravity : public ForceTerm {
public:
  static constexpr const char* kKind = "gravity";
  explicit Gravity(Vec2 acceleration) : ForceTerm(kKind), acceleration_(acceleration) {}
  Vec2 acceleration() const { return acceleration_; }

  Order order() const override { return Order::BeforeContacts; }
  void add_particle_forces(const Simulation& sim, long first, long last, Vec2* force,
                           double* torque) const override;

private:
  Vec2 acceleration_;
};

}  // namespace polydem
