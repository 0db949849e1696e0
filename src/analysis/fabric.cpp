// Rothenburg-Bathurst fabric and force anisotropies (analysis/fabric.hpp). Sums run over the
// contacts in their order in the contact list (by particle ids), so they do not depend on threads.
#include "analysis/fabric.hpp"

#include <algorithm>
#include <cmath>

#include "sim/simulation.hpp"
#include "util/constants.hpp"

namespace polydem {

namespace {

// The magnitude and the direction in [0, pi) of a second harmonic c e^{2i theta}.
void harmonic(double re, double im, double& amplitude, double& direction) {
  amplitude = std::hypot(re, im);
  direction = amplitude > 0.0 ? 0.5 * std::atan2(im, re) : 0.0;
  if (direction < 0.0) direction += kPi;
}

}  // namespace

Fabric rothenburg_bathurst(const std::vector<ContactSample>& contacts) {
  Fabric f;
  struct Direction {
    double c2, s2;  // cos 2 theta, sin 2 theta
  };
  std::vector<Direction> d;
  d.reserve(contacts.size());
  double c_sum = 0.0, s_sum = 0.0;
  for (const ContactSample& k : contacts) {
    const double len = norm(k.normal);
    if (!(len > 0.0)) {
      d.push_back({0.0, 0.0});
      continue;
    }
    const double x = k.normal.x / len, y = k.normal.y / len;
    d.push_back({x * x - y * y, 2.0 * x * y});
    c_sum += d.back().c2;
    s_sum += d.back().s2;
  }
  if (contacts.empty()) return f;
  const double count = static_cast<double>(contacts.size());
  harmonic(2.0 * c_sum / count, 2.0 * s_sum / count, f.ac, f.theta_c);
  const double ac_c2 = 2.0 * c_sum / count, ac_s2 = 2.0 * s_sum / count;
  double f0 = 0.0, n_re = 0.0, n_im = 0.0, t_re = 0.0, t_im = 0.0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    // 2 pi E(theta) = 1 + a_c cos 2(theta - theta_c) = 1 + Re(A conj(e^{2i theta})).
    const double density = std::max(0.05, 1.0 + ac_c2 * d[k].c2 + ac_s2 * d[k].s2);
    const double w = 1.0 / density;
    const double fn = contacts[k].fn, ft = contacts[k].ft;
    f0 += w * fn;
    n_re += w * fn * d[k].c2;
    n_im += w * fn * d[k].s2;
    // ft i e^{2i theta} = ft (-sin 2 theta + i cos 2 theta).
    t_re -= w * ft * d[k].s2;
    t_im += w * ft * d[k].c2;
  }
  if (!(f0 > 0.0)) return f;
  harmonic(2.0 * n_re / f0, 2.0 * n_im / f0, f.an, f.theta_n);
  harmonic(2.0 * t_re / f0, 2.0 * t_im / f0, f.at, f.theta_t);
  return f;
}

Fabric contact_fabric(const Simulation& sim) {
  const ContactList& c = sim.contacts();
  std::vector<ContactSample> samples;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.touching[k]) continue;
    // The force on j from i, f = -force[k], as the stress counts it: fn = f.n, ft = f.t.
    const Vec2 n = c.normal[k] * (1.0 / norm(c.normal[k]));
    const Vec2 t{-n.y, n.x};
    const Vec2 f = c.force[k] * -1.0;
    samples.push_back({n, dot(f, n), dot(f, t)});
  }
  return rothenburg_bathurst(samples);
}

}  // namespace polydem
