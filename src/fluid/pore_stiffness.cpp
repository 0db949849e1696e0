#include "fluid/pore_stiffness.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>

#include "util/error.hpp"

namespace polydem {

double ParticleStiffness::largest_translation() const {
  const double mean = 0.5 * (xx + yy), half = 0.5 * (xx - yy);
  return mean + std::sqrt(half * half + xy * xy);
}

std::vector<ParticleStiffness> exact_added_stiffness(const PoreNetwork& network, double dt,
                                                     const std::vector<int>& particles, bool flow) {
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
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  if (ldlt.info() != Eigen::Success)
    throw Error("pore stiffness: flow matrix not positive definite");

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

}  // namespace polydem
