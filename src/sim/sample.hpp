#pragma once
// Sample generation: random non-overlapping placement of polygons in a rectangle.
#include <string>
#include <vector>

namespace polydem {

class Simulation;

struct RandomSampleSpec {
  long count = 0;
  std::vector<int> shapes;        // shape indices
  std::vector<double> fractions;  // number fractions, same size as shapes (normalised here)
  int material = -1;
  unsigned long long seed = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // region
  long attempts_per_particle = 20000;
};

// Places spec.count particles with uniform random positions and orientations so that no two
// polygons overlap and every polygon lies inside the region. Shapes are drawn first (by their
// fractions) and placed largest first, which packs far better than drawing while placing.
// Deterministic for a given seed. Throws polydem::Error saying how many were placed when the
// region is too full. Returns the number placed.
long create_random_sample(Simulation& sim, const RandomSampleSpec& spec);

}  // namespace polydem
