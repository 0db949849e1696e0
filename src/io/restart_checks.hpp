#pragma once
// Internal to the restart-file code (restart*.cpp): the range and consistency checks of what a
// section read, before anything is installed. Every value of a restart file is checked as the
// deck command that sets it checks it (sim/value_checks.hpp), and the derived values (a
// shape's area, a particle's mass) against what they derive from, so that a damaged or edited
// file is refused with the dataset named instead of running with NaN or nonsense.
#include <string>
#include <vector>

#include "core/shape.hpp"
#include "fluid/pore_network.hpp"
#include "io/restart_group.hpp"
#include "sim/value_checks.hpp"

namespace polydem {

// g.fail(field, message) when `check` holds a problem.
void refuse(const RestartGroup& g, const ValueCheck& check);

// Every value of dataset or attribute `name` finite.
void require_finite(const RestartGroup& g, const std::string& name,
                    const std::vector<double>& values);

// No two of `names` equal (shape or material names).
void require_unique_names(const RestartGroup& g, const std::vector<std::string>& names,
                          const std::string& what);

// The stored shape against the one its vertices make: convex, counter-clockwise around their
// centroid, and area, polar moment, bounding radius and smallest width as they compute
// (relative 1e-9).
void check_stored_shape(const RestartGroup& g, const Shape& stored);

// The neighbour-list skin: 0 (automatic) or positive, at most twice the largest bounding
// radius of the file's shapes (a larger skin makes every pair a candidate).
void check_skin(const RestartGroup& g, double skin);

// Integer attribute `name` read as a flag: 0 or 1, anything else refused.
bool read_flag(const RestartGroup& g, const std::string& name);

// The water of a cylinder shear, stored in dataset `field`: kw, viscosity, diameter and u0 in
// the ranges `undrained cylinder` takes (fluid/pore_network.hpp, one rule).
void check_water_settings(const RestartGroup& g, const std::string& field,
                          const PoreNetworkSettings& settings);

// String attribute `name`: the pipes of `undrained cylinder ... pipes` ("uniform" or "throat").
PipeModel read_pipe_model(const RestartGroup& g, const std::string& name);

// |value - expected| <= 1e-9 |expected|, expected finite.
bool agrees(double value, double expected);

}  // namespace polydem
