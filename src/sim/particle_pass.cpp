#include "sim/particle_pass.hpp"

#include "boundary/walls.hpp"

namespace polydem {

template <class Box>
void particle_pass(Particles& p, const ContactList& contacts, const ParticleTerms& terms,
                   double* wall_histories, double dt, ForceMode mode, long first, long last,
                   ParticlePassResult& result) {
  const bool step = mode == ForceMode::Step;
  const bool local = terms.contact.damping == Damping::Local;
  const double alpha = terms.contact.local_alpha;
  const bool relative = terms.contact.frame == DampingFrame::Relative;
  const Box& box = static_cast<const Box&>(terms.box);
  const bool boxed = box.present();
  std::vector<WallContact>& records = result.wall_contacts;
  records.clear();
  WallForceStats deepest;
  long fast = -1;
  for (long i = first; i < last; ++i) {
    Vec2 f = terms.before.force ? terms.before.force[i] : Vec2{};
    double torque = terms.before.torque ? terms.before.torque[i] : 0.0;
    add_pair_forces(contacts, p.position[i], i, f, torque);
    if (boxed) {
      double* history = wall_histories + kWallCount * i;
      if (box.within_reach(p.position[i], p.radius[i]))  // most are not
        box.particle_contacts(p, i, terms.materials, terms.contact, terms.field, dt, step, history,
                              f, torque, records, deepest);
      else if (step)
        history[0] = history[1] = history[2] = history[3] = 0.0;
    }
    if (terms.after.force) f += terms.after.force[i];
    if (terms.after.torque) torque += terms.after.torque[i];
    p.force[i] = f;
    p.torque[i] = torque;
    if (!step) continue;
    if (local) {
      const Vec2 v = relative ? p.velocity[i] - terms.field.at(p.position[i]) : p.velocity[i];
      add_local_damping(alpha, v, p.omega[i], f, torque);
    }
    const Vec2 imposed = terms.reversed ? terms.field.at(p.position[i]) : Vec2{};
    const Vec2 v_old = p.velocity[i] - imposed;
    const double omega_old = p.omega[i];
    p.velocity[i] += f * (dt / p.mass[i]);
    p.omega[i] += torque * (dt / p.inertia[i]);
    if (terms.reversed) {
      const Vec2 v_new = p.velocity[i] - imposed;
      const double m = p.mass[i], inertia = p.inertia[i];
      double reversed = 0.0;
      if (m * dot(v_old, v_new) + inertia * omega_old * p.omega[i] < 0.0) {  // rare
        const double e_old = 0.5 * (m * norm2(v_old) + inertia * omega_old * omega_old);
        const double e_new = 0.5 * (m * norm2(v_new) + inertia * p.omega[i] * p.omega[i]);
        if (e_new > e_old) reversed = e_new;
      }
      terms.reversed[i] = reversed;
    }
    p.position[i] += p.velocity[i] * dt;
    p.angle[i] += p.omega[i] * dt;
    p.update_outline(i, terms.shapes[p.shape[i]]);
    // Blow-up guard: a particle that moves more than half its radius in one step. On squares
    // (no square roots); NaN fails every comparison, so it is caught too.
    const double r = p.radius[i];
    const double spin = p.omega[i] * r;
    if (!(norm2(p.velocity[i]) + spin * spin <= 0.25 * (r / dt) * (r / dt)) &&
        (fast < 0 || p.id[i] < p.id[fast]))
      fast = i;  // the smallest id, whatever the storage order
  }
  result.walls = deepest;
  result.too_fast = fast;
}

template void particle_pass<Walls>(Particles&, const ContactList&, const ParticleTerms&, double*,
                                   double, ForceMode, long, long, ParticlePassResult&);
template void particle_pass<Boundary>(Particles&, const ContactList&, const ParticleTerms&, double*,
                                      double, ForceMode, long, long, ParticlePassResult&);

}  // namespace polydem
