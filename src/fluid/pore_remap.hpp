#pragma once
// Remeshing: the water of the old pores goes to the new ones (at the same positions), so that the
// total water W = sum_i S_i (1 + u_i / Kw) is conserved to round-off and the pressure field does
// not jump (PHYSICS.md section 4: copying each new pore's pressure from the old pore holding its
// barycentre, as YADE does, does not conserve water).
//
// The water of a pore is split in two: its storage volume S_i and its excess E_i = S_i u_i / Kw,
// the compression that carries the pressure. remap_pressures hands the excess over with
// remap_by_void below, and the volume part as r S_k, r = sum_j S_j (old) / sum_k S_k (new), so
//   u_k = Kw (r - 1) + Kw E_k / S_k   and   sum_k S_k (1 + u_k / Kw) = sum_j S_j + sum_j E_j = W.
// r - 1 is the difference between the rate-form volumes and the exact ones, summed over the
// sample: it shifts all pressures alike, instead of a pore's own volume error becoming a
// pressure spike of Kw times it in that pore.
//
// remap_by_void: a new pore with the same three vertices as an old one (the same particles, the
// same wall points) is the same triangle: it takes that pore's amount. The rest of the old pores
// each share their amount among the new pores they overlap, in proportion to the void of the
// overlap,
//   w_jk = max(area(T_j n T_k) - sum_P area(P n T_j n T_k), 0),
// so it goes where its old pore's void went: a uniform pressure stays uniform, a smooth one in
// place. The shares of an old pore are normalised by their sum, so its amount is handed out
// exactly. An old pore with no void in any overlap shares by overlap area; one that covers no
// area (turned over to zero area) gives its amount to the new pore nearest its centre.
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

// The amount of each new pore. old_positions and new_positions: the vertex positions of the two
// meshes now; old_amount: one value per old pore (the excess water E_j, m^3).
std::vector<double> remap_by_void(const PoreMesh& old_mesh, const std::vector<Vec2>& old_positions,
                                  const std::vector<double>& old_amount, const PoreMesh& new_mesh,
                                  const std::vector<Vec2>& new_positions,
                                  const Particles& particles, const Walls& walls,
                                  RemapStats* stats = nullptr);

// The pressures of the new pores (Pa), from the old pores' storage volumes and pressures and the
// new pores' storage volumes, by the scheme above. *pressure_shift (if not null) gets Kw (r - 1).
std::vector<double> remap_pressures(
    const PoreMesh& old_mesh, const std::vector<Vec2>& old_positions,
    const std::vector<double>& old_storage, const std::vector<double>& old_pressure,
    const PoreMesh& new_mesh, const std::vector<Vec2>& new_positions,
    const std::vector<double>& new_storage, const Particles& particles, const Walls& walls,
    double kw, RemapStats* stats = nullptr, double* pressure_shift = nullptr);

}  // namespace polydem
