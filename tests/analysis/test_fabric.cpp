// Rothenburg-Bathurst anisotropies (analysis/fabric.hpp) of synthetic contact sets whose
// densities and mean forces are the model's Fourier series: the estimators return the
// anisotropies and directions they were made with, and the stress of such a set obeys
// q/p = 2 (a_c + a_n + a_t) / (2 + a_c a_n) with p = (s1 + s3)/2, q = s1 - s3 (so q/p is
// a_c + a_n + a_t to first order, not half of it).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/fabric.hpp"
#include "util/constants.hpp"

using namespace polydem;

namespace {

struct Model {
  double ac, an, at;
  double theta_c, theta_n, theta_t;  // radians
};

// M contacts at the quantiles of E(theta) (Newton on phi + (a/2) sin 2 phi = 2 pi u, phi =
// theta - theta_c), each with the model's mean normal and tangential forces at its direction:
// every sum over them is a midpoint rule of a smooth periodic integrand, exact to round-off.
std::vector<ContactSample> synthetic(const Model& m, int count, double f0 = 250.0) {
  std::vector<ContactSample> out;
  for (int k = 0; k < count; ++k) {
    const double target = 2.0 * kPi * (k + 0.5) / count;
    double phi = target;
    for (int it = 0; it < 50; ++it)
      phi -= (phi + 0.5 * m.ac * std::sin(2 * phi) - target) / (1.0 + m.ac * std::cos(2 * phi));
    const double theta = m.theta_c + phi;
    const double fn = f0 * (1.0 + m.an * std::cos(2 * (theta - m.theta_n)));
    const double ft = -f0 * m.at * std::sin(2 * (theta - m.theta_t));
    out.push_back({{3.0 * std::cos(theta), 3.0 * std::sin(theta)}, fn, ft});
  }
  return out;
}

double wrap(double angle) { return std::remainder(angle, kPi); }

}  // namespace

TEST(Fabric, EstimatorsReturnTheAnisotropiesAndDirectionsOfTheModel) {
  const Model models[] = {{0.3, 0.5, 0.15, 90 * kDegree, 90 * kDegree, 90 * kDegree},
                          {0.1, 0.8, 0.3, 20 * kDegree, 65 * kDegree, 130 * kDegree},
                          {0.6, 0.2, 0.05, 0.0, 170 * kDegree, 45 * kDegree}};
  for (const Model& m : models) {
    const Fabric f = rothenburg_bathurst(synthetic(m, 4000));
    EXPECT_NEAR(f.ac, m.ac, 1e-10);
    EXPECT_NEAR(f.an, m.an, 1e-10);
    EXPECT_NEAR(f.at, m.at, 1e-10);
    EXPECT_NEAR(wrap(f.theta_c - m.theta_c), 0.0, 1e-9);
    EXPECT_NEAR(wrap(f.theta_n - m.theta_n), 0.0, 1e-9);
    EXPECT_NEAR(wrap(f.theta_t - m.theta_t), 0.0, 1e-9);
    EXPECT_GE(f.theta_c, 0.0);
    EXPECT_LT(f.theta_c, kPi);
  }
  EXPECT_EQ(rothenburg_bathurst({}).ac, 0.0);
}

// The stress of the set with branch vectors along the normals, sigma = sum f (x) n / V, against
// the model's closed form: coaxial anisotropies (axial compression along y).
TEST(Fabric, StressRatioOfAModelSetIsTwiceTheSumOverTwoPlusTheProduct) {
  for (const Model& m :
       {Model{0.3, 0.5, 0.15, kPi / 2, kPi / 2, kPi / 2},
        Model{0.05, 0.1, 0.02, kPi / 2, kPi / 2, kPi / 2}, Model{0.5, 0.7, 0.3, 0.0, 0.0, 0.0}}) {
    double xx = 0.0, yy = 0.0, xy = 0.0;
    for (const ContactSample& c : synthetic(m, 4000)) {
      const Vec2 n = c.normal * (1.0 / norm(c.normal));
      const Vec2 f = c.fn * n + c.ft * Vec2{-n.y, n.x};
      xx += f.x * n.x;
      yy += f.y * n.y;
      xy += 0.5 * (f.x * n.y + f.y * n.x);
    }
    const double centre = 0.5 * (xx + yy), radius = std::hypot(0.5 * (xx - yy), xy);
    const double s1 = centre + radius, s3 = centre - radius;
    const double q_over_p = (s1 - s3) / (0.5 * (s1 + s3));
    const double sum = m.ac + m.an + m.at;
    EXPECT_NEAR(q_over_p, 2.0 * sum / (2.0 + m.ac * m.an), 1e-10);
    // And the first-order relation is within the product term: for small anisotropies q/p is
    // the sum, not half of it.
    EXPECT_NEAR(q_over_p / sum, 1.0, 0.5 * m.ac * m.an + 1e-10);
  }
}
