#include "fluid/drainage.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "fluid/pore_network.hpp"
#include "util/constants.hpp"

namespace polydem {

namespace {

// y = L x, the pipes' Laplacian (fixed order: pipe by pipe).
void apply_laplacian(const FlowLinks& links, const std::vector<double>& x, std::vector<double>& y) {
  std::fill(y.begin(), y.end(), 0.0);
  for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
    const int i = links.pipe_pores[k][0], j = links.pipe_pores[k][1];
    const double q = links.pipe_conductance[k] * (x[i] - x[j]);
    y[i] += q;
    y[j] -= q;
  }
}

// phi minus its M-weighted mean: M-orthogonal to the uniform pressure.
void remove_uniform(const std::vector<double>& m, std::vector<double>& phi) {
  double sum = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    sum += m[i] * phi[i];
    mass += m[i];
  }
  const double mean = sum / mass;
  for (double& p : phi) p -= mean;
}

double rayleigh_quotient(const FlowLinks& links, const std::vector<double>& m,
                         const std::vector<double>& phi, std::vector<double>& work) {
  apply_laplacian(links, phi, work);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    num += phi[i] * work[i];
    den += m[i] * phi[i] * phi[i];
  }
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace

EqualisationMode slowest_equalisation(const FlowLinks& links, const std::vector<double>& storage,
                                      double kw, const std::vector<Vec2>& centres, int iterations) {
  EqualisationMode best;
  const std::size_t n = storage.size();
  if (n < 2 || centres.size() != n || !(kw > 0.0) || links.pipe_pores.empty()) return best;
  std::vector<double> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = storage[i] / kw;

  // The start: the slower of the two cosines across the sample.
  Vec2 lo = centres[0], hi = centres[0];
  for (const Vec2& c : centres) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  std::vector<double> work(n), phi;
  double rate = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    const double a = axis == 0 ? lo.x : lo.y;
    const double span = axis == 0 ? hi.x - lo.x : hi.y - lo.y;
    if (!(span > 0.0)) continue;
    std::vector<double> trial(n);
    for (std::size_t i = 0; i < n; ++i)
      trial[i] = std::cos(kPi * ((axis == 0 ? centres[i].x : centres[i].y) - a) / span);
    remove_uniform(m, trial);
    const double r = rayleigh_quotient(links, m, trial, work);
    if (r > 0.0 && r < rate) {
      rate = r;
      phi = std::move(trial);
    }
  }
  if (phi.empty()) return best;

  // Inverse iteration: (L + sigma M) x = M phi, x M-orthogonal to the uniform pressure. sigma, a
  // thousandth of the start's rate, makes the matrix definite (L alone is singular: uniform
  // pressures) without changing which pattern comes out.
  const double sigma = 1e-3 * rate;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * links.pipe_pores.size() + n);
  for (std::size_t i = 0; i < n; ++i)
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), sigma * m[i]);
  for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
    const int i = links.pipe_pores[k][0], j = links.pipe_pores[k][1];
    const double c = links.pipe_conductance[k];
    entries.emplace_back(i, i, c);
    entries.emplace_back(j, j, c);
    entries.emplace_back(i, j, -c);
    entries.emplace_back(j, i, -c);
  }
  Eigen::SparseMatrix<double> a(static_cast<int>(n), static_cast<int>(n));
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  if (ldlt.info() != Eigen::Success) return best;
  Eigen::VectorXd rhs(static_cast<int>(n));
  for (int step = 0; step < iterations; ++step) {
    for (std::size_t i = 0; i < n; ++i) rhs[static_cast<int>(i)] = m[i] * phi[i];
    const Eigen::VectorXd x = ldlt.solve(rhs);
    for (std::size_t i = 0; i < n; ++i) phi[i] = x[static_cast<int>(i)];
    remove_uniform(m, phi);
    double largest = 0.0;
    for (double p : phi) largest = std::max(largest, std::abs(p));
    if (!(largest > 0.0)) return best;
    for (double& p : phi) p /= largest;
    const double r = rayleigh_quotient(links, m, phi, work);
    const bool settled = std::abs(r - rate) <= 1e-12 * rate;
    rate = r;
    if (settled) break;
  }
  best.rate = rate;
  best.shape = std::move(phi);
  return best;
}

EqualisationMode slowest_equalisation(const PoreNetwork& network, const Particles& particles,
                                      const Walls& walls, int iterations) {
  const std::vector<Vec2> x = network.vertex_positions(particles, walls);
  std::vector<Vec2> centres(network.pore_count());
  for (std::size_t i = 0; i < centres.size(); ++i) centres[i] = pore_centre(network.mesh(), x, i);
  return slowest_equalisation(network.links(), network.storage(), network.settings().kw, centres,
                              iterations);
}

double pressure_spread(const PoreNetwork& network) {
  const std::vector<double>& u = network.pressure();
  const std::vector<double>& s = network.storage();
  if (u.size() < 2 || s.size() != u.size()) return 0.0;
  double mass = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    mass += s[i];
    mean += s[i] * u[i];
  }
  if (!(mass > 0.0)) return 0.0;
  mean /= mass;
  double var = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) var += s[i] * (u[i] - mean) * (u[i] - mean);
  return std::sqrt(var / mass);
}

double drainage_number(double equalisation_time, double rate) {
  return equalisation_time * std::abs(rate) / 0.01;
}

double flow_pressure(double equalisation_time, double kw, double rate) {
  return std::isfinite(equalisation_time) ? kw * std::abs(rate) * equalisation_time : 0.0;
}

}  // namespace polydem
