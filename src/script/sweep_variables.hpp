#pragma once
// The variables that tell partitions apart or share work between them, with LAMMPS's rules:
//   world    one value per partition: partition K sees value K+1 (the count must equal the
//            number of partitions)
//   universe a list of values, at least one per partition; partition K starts with value K+1,
//            and `next` gives it the lowest value no partition has taken yet
//   uloop    the same with the integers 1..N (`pad`: 01 02 ... as wide as N)
// The universe and uloop variables alive at one time form one sweep: they have the same number
// of values, and `next` must name every one of them, so that they all move to the same value.
// When a `next` finds no value left, all of them are deleted and the next `jump` is skipped, as
// for index and loop variables. Where the values come from is script/universe.hpp.
#include <string>
#include <vector>

#include "script/universe.hpp"
#include "script/variables.hpp"

namespace polydem::script {

// Each returns without change when the name exists already (as for index and loop variables).
// Throw polydem::Error when the count does not suit the number of partitions, or differs from
// that of the sweep's other variables.
void define_world(Variables& variables, const Universe& universe, const std::string& name,
                  const std::vector<std::string>& values);
void define_universe(Variables& variables, Universe& universe, const std::string& name,
                     const std::vector<std::string>& values);
void define_uloop(Variables& variables, Universe& universe, const std::string& name, long count,
                  bool pad);

// True when one of `names` is a universe or uloop variable: `next` then goes through
// next_in_sweep.
bool names_sweep_variable(const Variables& variables, const std::vector<std::string>& names);

// `next` on the sweep's variables: moves them all to the next value handed to this partition.
// Returns false when none was left (the variables are then deleted). Throws polydem::Error when
// `names` mixes other styles in, or leaves out one of the sweep's variables.
bool next_in_sweep(Variables& variables, Universe& universe, const std::vector<std::string>& names);

}  // namespace polydem::script
