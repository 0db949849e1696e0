#pragma once
// The throat model of the cylinder method's pipes (`undrained cylinder ... pipes throat`,
// manual/commands/undrained.md, Pipes): each pipe's diameter follows the aperture of the pore
// edge it crosses, so that the network's permeability follows the packing (a looser sample has
// wider throats) where uniform pipes keep one diameter whatever the void ratio.
//
// The aperture of a pipe is the void length of the edge shared by its two pores: the edge joins
// the centroids of the two grains that bound the throat (or a grain and a wall point), and
// everything of it inside a grain (any grain that crosses it, overlaps counted once) is solid.
// Two grains in contact across the edge close it in the plane of the slab; the water of a real
// (3D) packing still flows around such a contact, out of the plane, as flow schemes for 2D DEM
// keep a residual aperture at a contact (Itasca's PFC2D fluid-flow logic). So every throat gets
// a residual a_res = kResidualThroat times the mesh spacing (the grains' mean size) on top of
// its aperture, and the network stays connected.
//
// Pipe diameter: d_k = D (a_k + a_res) / a_ref, a_ref = kReferenceThroat times the mesh spacing
// (fixed at the start of the shear). kReferenceThroat is calibrated so that the reference
// study's uniform pipes stay its calibration point: on the study's dense 1000-grain sample at
// 200 kPa (examples/study, seed 7), the throat model with D = 450 um has the permeability of
// uniform 450 um pipes (the mean of x and y; manual/commands/undrained.md, Permeability, has
// the figures). The conductance of every pipe (and so the permeability,
// fluid/permeability.hpp) is proportional to D^4 in both models.
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "fluid/pore_mesh.hpp"

namespace polydem {

// How the cylinder method sizes its pipes: all of diameter D (the reference study), or by the
// throat aperture (above).
enum class PipeModel { kUniform, kThroat };
const char* pipe_model_name(PipeModel model);  // "uniform", "throat"

// a_res and a_ref over the mesh spacing (see above). On the dense 250-grain sample of the tests
// (200 kPa) 19% of the throats are closed, the median aperture is 0.043 of the spacing, 90% are
// below 0.34: a_res is about half the median.
constexpr double kResidualThroat = 0.02;
constexpr double kReferenceThroat = 0.03871;

// The void length of each pipe's edge (m), in mesh.pipes' order, at the given vertex positions.
std::vector<double> throat_apertures(const PoreMesh& mesh,
                                     const std::vector<Vec2>& vertex_positions,
                                     const Particles& particles, const Walls& walls);

// d = D (aperture + kResidualThroat spacing) / (kReferenceThroat spacing).
double throat_diameter(double diameter, double aperture, double spacing);

}  // namespace polydem
