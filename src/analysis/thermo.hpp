#pragma once
// Thermo keywords: named scalar measurements of the simulation (step, time, ke, q, ea, ...),
// shown by thermo_style and usable as terms in equal-style expressions. Read-only.
#include <string>
#include <vector>

namespace polydem {

class Simulation;

// Sets `value` and returns true when `name` is a thermo keyword; false for an unknown name.
// Throws polydem::Error when the keyword exists but cannot be evaluated now (for example a
// strain before any shear).
bool thermo_value(const Simulation& sim, const std::string& name, double& value);

// All thermo keyword names, for documentation and error messages.
std::vector<std::string> thermo_keywords();

}  // namespace polydem
