#include "fluid/pore_stiffness.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "fluid/pore_forces.hpp"
#include "util/error.hpp"

namespace polydem {

double ParticleStiffness::largest_translation() const {
  const double mean = 0.5 * (xx + yy), half = 0.5 * (xx - yy);
  return mean + std::sqrt(half * half + xy * xy);
}

namespace {

// A = diag(S / Kw) + dt L (L the pipes' and drains' conductances), factorised.
using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

// The power iteration stops when the Rayleigh quotient moves by less than this fraction, or
// after so many iterations (then it is within the cluster of the largest eigenvalues).
constexpr double kPowerTolerance = 1e-6;
constexpr int kPowerIterations = 1000;

void factor_flow_matrix(const PoreNetwork& network, double dt, bool flow, Factor& ldlt) {
  const FlowLinks& links = network.links();
  const int n = static_cast<int>(links.pores);
  const double kw = network.settings().kw;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, network.storage()[i] / kw);
  if (flow) {
    for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
      const int a = links.pipe_pores[k][0], b = links.pipe_pores[k][1];
      const double c = dt * links.pipe_conductance[k];
      entries.emplace_back(a, a, c);
      entries.emplace_back(b, b, c);
      entries.emplace_back(a, b, -c);
      entries.emplace_back(b, a, -c);
    }
    for (std::size_t k = 0; k < links.drain_pore.size(); ++k)
      entries.emplace_back(links.drain_pore[k], links.drain_pore[k],
                           dt * links.drain_conductance[k]);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  ldlt.compute(a);
  if (ldlt.info() != Eigen::Success)
    throw Error("pore stiffness: flow matrix not positive definite");
}

}  // namespace

std::vector<ParticleStiffness> exact_added_stiffness(const PoreNetwork& network, double dt,
                                                     const std::vector<int>& particles, bool flow) {
  const int n = static_cast<int>(network.links().pores);
  Factor ldlt;
  factor_flow_matrix(network, dt, flow, ldlt);

  const VolumeGradient& g = network.gradient();
  const GradientColumns by_particle = gradient_columns(g, network.particle_count());
  std::vector<ParticleStiffness> out;
  for (int p : particles) {
    Eigen::MatrixXd columns = Eigen::MatrixXd::Zero(n, 3);
    for (int k = by_particle.begin[p]; k < by_particle.begin[p + 1]; ++k) {
      const int i = by_particle.pore[k], e = by_particle.entry[k];
      columns(i, 0) = g.d_position[e].x;
      columns(i, 1) = g.d_position[e].y;
      columns(i, 2) = g.d_angle[e];
    }
    const Eigen::MatrixXd solved = ldlt.solve(columns);
    const Eigen::MatrixXd k = columns.transpose() * solved;
    ParticleStiffness s;
    s.xx = k(0, 0);
    s.xy = 0.5 * (k(0, 1) + k(1, 0));
    s.yy = k(1, 1);
    s.angle = k(2, 2);
    out.push_back(s);
  }
  return out;
}

double largest_water_frequency_squared(const PoreNetwork& network, double dt,
                                       const std::vector<double>& mass,
                                       const std::vector<double>& inertia) {
  const VolumeGradient& g = network.gradient();
  const std::size_t particles = network.particle_count();
  const int n = static_cast<int>(network.links().pores);
  if (n == 0 || particles == 0) return 0.0;
  if (mass.size() < particles || inertia.size() < particles)
    throw Error("pore stiffness: one mass and one inertia per particle expected");
  Factor ldlt;
  factor_flow_matrix(network, dt, true, ldlt);
  // B = M^-1/2 G^T A^-1 G M^-1/2 over (x, y, theta) of every particle, applied without forming
  // it; power iteration from a fixed vector that is not orthogonal to any mode.
  std::vector<double> scale(3 * particles);
  for (std::size_t p = 0; p < particles; ++p) {
    scale[3 * p] = scale[3 * p + 1] = mass[p] > 0.0 ? 1.0 / std::sqrt(mass[p]) : 0.0;
    scale[3 * p + 2] = inertia[p] > 0.0 ? 1.0 / std::sqrt(inertia[p]) : 0.0;
  }
  // (Integer arithmetic only, so that the step it sets is the same on every machine.)
  std::vector<double> x(3 * particles);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = 1.0 + static_cast<double>((k * 2654435761u) % 1000u) / 2000.0;
  Eigen::VectorXd w(n);
  std::vector<double> pressure(static_cast<std::size_t>(n));
  std::vector<Vec2> force(particles);
  std::vector<double> torque(particles);
  double lambda = 0.0;
  for (int iteration = 0; iteration < kPowerIterations; ++iteration) {
    double norm = 0.0;
    for (double v : x) norm += v * v;
    norm = std::sqrt(norm);
    if (!(norm > 0.0)) return 0.0;
    for (double& v : x) v /= norm;
    // w = G M^-1/2 x: the pore volume changes of the motion x.
    for (std::size_t i = 0; i < g.pore_count(); ++i) {
      double dv = 0.0;
      for (int k = g.row_begin[i]; k < g.row_begin[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(g.particle[k]);
        dv += g.d_position[k].x * scale[3 * p] * x[3 * p] +
              g.d_position[k].y * scale[3 * p + 1] * x[3 * p + 1] +
              g.d_angle[k] * scale[3 * p + 2] * x[3 * p + 2];
      }
      w[static_cast<int>(i)] = dv;
    }
    const Eigen::VectorXd du = ldlt.solve(w);  // the pressure answer, A^-1 w
    const double next = w.dot(du);             // x^T B x, |x| = 1
    // x = M^-1/2 G^T du: the forces of that answer (as the step computes pressure forces),
    // per unit of sqrt(mass).
    for (int i = 0; i < n; ++i) pressure[static_cast<std::size_t>(i)] = du[i];
    std::fill(force.begin(), force.end(), Vec2{});
    std::fill(torque.begin(), torque.end(), 0.0);
    add_pressure_forces(g, pressure, force.data(), torque.data());
    for (std::size_t p = 0; p < particles; ++p) {
      x[3 * p] = scale[3 * p] * force[p].x;
      x[3 * p + 1] = scale[3 * p + 1] * force[p].y;
      x[3 * p + 2] = scale[3 * p + 2] * torque[p];
    }
    const bool settled = std::fabs(next - lambda) <= kPowerTolerance * next;
    lambda = next;
    if (settled) break;
  }
  return lambda;
}

}  // namespace polydem
