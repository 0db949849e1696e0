#pragma once
// Remeshing: what the old pores held goes to the new ones (at the same positions), so that the
// total water W = sum_i (V_i + S_i u_i / Kw) is conserved to round-off and the pressure field does
// not jump (manual/physics.md, Remeshing: copying each new pore's pressure from the old pore
// holding its barycentre, as YADE does, does not conserve water).
//
// remap_weights: a new pore with the same three vertices as an old one (the same particles, the
// same wall points) is the same triangle: it takes all of that pore. The other old pores each
// share themselves among the new pores they overlap, in proportion to the void of the overlap,
//   w_jk = max(area(T_j n T_k) - sum_P area(P n T_j n T_k), 0),
// normalised so that the fractions of an old pore add up to 1 (what it held is handed out
// exactly). An old pore with no void in any overlap shares by overlap area; one that covers no
// area (turned over to zero area) goes to the new pore nearest its centre.
//
// remap_pressures: the new pressure is the storage-weighted mean of the old ones, each old pore
// weighing S_j w_jk: u_k = sum_j S_j f_jk u_j / sum_j S_j f_jk. A uniform pressure stays uniform
// exactly and a smooth one stays in place; an unchanged pore keeps its pressure.
// PoreNetwork::remesh then adds one uniform shift that makes W exact: Kw times the difference
// between the rate-form volumes and the exact ones summed over the sample (the drift of the rate
// form), plus the (small: of order u/Kw) difference in excess water the averaging made, over the
// total storage. A pore's own volume error does not become a pressure spike of Kw times it in that
// pore.
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "fluid/pore_mesh.hpp"

namespace polydem {

struct RemapStats {
  std::vector<int> same_as_old;  // per new pore: the old pore with the same triangle, or -1
  int unchanged = 0;             // new pores that are an old pore
  int changed_old = 0;           // old pores shared by overlap
  int changed_new = 0;           // new pores filled by overlap
};

// Fraction[k] of old pore from[k] goes to new pore to[k]; entries in old-pore order.
struct RemapWeights {
  std::size_t old_count = 0, new_count = 0;
  std::vector<int> from, to;
  std::vector<double> fraction;
};

// old_positions and new_positions: the vertex positions of the two meshes now.
RemapWeights remap_weights(const PoreMesh& old_mesh, const std::vector<Vec2>& old_positions,
                           const PoreMesh& new_mesh, const std::vector<Vec2>& new_positions,
                           const Particles& particles, const Walls& walls,
                           RemapStats* stats = nullptr);

// An extensive amount (one value per old pore) handed to the new pores.
std::vector<double> remap_amounts(const RemapWeights& weights,
                                  const std::vector<double>& old_amount);

// The new pores' pressures (see above; a new pore that gets nothing takes the mean).
std::vector<double> remap_pressures(const RemapWeights& weights,
                                    const std::vector<double>& old_storage,
                                    const std::vector<double>& old_pressure);

}  // namespace polydem
