#include "fluid/permeability.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>

#include "fluid/pore_network.hpp"
#include "util/error.hpp"

namespace polydem {

DarcyFlow steady_flow(const FlowLinks& links, int in_side, int out_side, double pressure_drop) {
  DarcyFlow flow;
  flow.pressure_drop = pressure_drop;
  const int n = static_cast<int>(links.pores);
  if (n == 0) return flow;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * links.pipe_pores.size() + links.drain_pore.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
    const int i = links.pipe_pores[k][0], j = links.pipe_pores[k][1];
    const double c = links.pipe_conductance[k];
    entries.emplace_back(i, i, c);
    entries.emplace_back(j, j, c);
    entries.emplace_back(i, j, -c);
    entries.emplace_back(j, i, -c);
  }
  for (std::size_t k = 0; k < links.drain_pore.size(); ++k) {
    const int side = links.drain_side[k], i = links.drain_pore[k];
    if (side != in_side && side != out_side) continue;  // a closed wall
    entries.emplace_back(i, i, links.drain_conductance[k]);
    if (side == in_side) rhs[i] += links.drain_conductance[k] * pressure_drop;
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  if (ldlt.info() != Eigen::Success)
    throw Error("permeability: the network's steady flow has no solution (pores cut off)");
  const Eigen::VectorXd u = ldlt.solve(rhs);
  flow.pressure.assign(u.data(), u.data() + n);
  for (std::size_t k = 0; k < links.drain_pore.size(); ++k) {
    const int side = links.drain_side[k], i = links.drain_pore[k];
    if (side == in_side) flow.inflow += links.drain_conductance[k] * (pressure_drop - u[i]);
    if (side == out_side) flow.outflow += links.drain_conductance[k] * u[i];
  }
  return flow;
}

DarcyFlow steady_darcy_flow(const PoreNetwork& network, const Walls& walls, int axis,
                            double pressure_drop) {
  if (axis != 0 && axis != 1) throw Error("permeability: axis must be 0 (x) or 1 (y)");
  const PoreMesh& mesh = network.mesh();
  FlowLinks links;
  links.pores = mesh.pore_count();
  links.pipe_conductance = network.pipe_conductances();
  for (const Pipe& pipe : mesh.pipes) links.pipe_pores.push_back({pipe.pore[0], pipe.pore[1]});
  links.drain_conductance = network.face_conductances();
  for (const WallFace& face : mesh.wall_faces) {
    links.drain_pore.push_back(face.pore);
    links.drain_side.push_back(face.side);
  }
  DarcyFlow flow = axis == 0 ? steady_flow(links, kLeft, kRight, pressure_drop)
                             : steady_flow(links, kBottom, kTop, pressure_drop);
  flow.axis = axis;
  flow.length = axis == 0 ? walls.width() : walls.height();
  flow.section = axis == 0 ? walls.height() : walls.width();
  flow.thickness = network.settings().thickness;
  flow.permeability = darcy_permeability(flow.inflow, network.settings().viscosity, pressure_drop,
                                         flow.length, flow.section, flow.thickness);
  return flow;
}

double darcy_permeability(double flow, double viscosity, double pressure_drop, double length,
                          double section, double thickness) {
  return viscosity * flow * length / (pressure_drop * section * thickness);
}

double hydraulic_conductivity(double permeability) {
  return permeability * kWaterDensity * kStandardGravity / kWaterViscosity;
}

Permeability network_permeability(const PoreNetwork& network, const Walls& walls) {
  Permeability k;
  k.kx = steady_darcy_flow(network, walls, 0).permeability;
  k.ky = steady_darcy_flow(network, walls, 1).permeability;
  return k;
}

double diameter_for_permeability(double diameter, double permeability, double target) {
  return diameter * std::pow(target / permeability, 0.25);
}

}  // namespace polydem
