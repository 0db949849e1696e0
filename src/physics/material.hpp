#pragma once
#include <string>

namespace polydem {

// `material NAME density RHO kn KN ks KS friction MU`. Units: density kg/m^3; kn in N/m for
// the depth and energy laws (force on the slab of thickness t per metre of mean penetration depth)
// or N/m^2 for the area law (force per square metre of overlap area); ks in N/m (tangential force
// per metre of tangential displacement); friction is the Coulomb coefficient.
struct Material {
  std::string name;
  double density = 0.0;
  double kn = 0.0;
  double ks = 0.0;
  double friction = 0.0;
};

// Properties of a contact between two materials: stiffnesses in series-equivalent harmonic
// mean (equal to the common value for one material), the smaller friction coefficient.
struct PairProperties {
  double kn = 0.0;
  double ks = 0.0;
  double friction = 0.0;
  // The energy law's reference length L of the contact (m; physics/contact_law.hpp), set per
  // contact from the two outlines; 0 for the other laws.
  double reference_length = 0.0;
};

inline double harmonic_mean(double a, double b) {
  return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0;
}

inline PairProperties pair_properties(const Material& a, const Material& b) {
  return {harmonic_mean(a.kn, b.kn), harmonic_mean(a.ks, b.ks),
          a.friction < b.friction ? a.friction : b.friction};
}

}  // namespace polydem
