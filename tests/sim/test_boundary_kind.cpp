// A box that is not the engine's walls, written in the test tree alone against the boundary
// interface (boundary/boundary.hpp): four straight faces that push a grain by a linear spring on
// the overlap of its bounding circle with the face, frictionless. The consolidation stage, the
// servo, the stresses and the particle pass use only the interface, so a sample consolidates
// against it as it does against walls; the Love-Weber stress then agrees with the box's, and the
// identity Love-Weber + dynamic = the moment of the box's contact forces holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "analysis/measure.hpp"
#include "analysis/soil.hpp"
#include "boundary/boundary.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

class CircleBox final : public Boundary {
public:
  CircleBox(std::array<double, kWallCount> edges, double kn) : edges_(edges), kn_(kn) {}

  const char* kind() const override { return "circle box"; }
  std::unique_ptr<Boundary> clone() const override { return std::make_unique<CircleBox>(*this); }
  bool present() const override { return true; }
  double extent(int axis) const override {
    return axis == kPairX ? edges_[kRight] - edges_[kLeft] : edges_[kTop] - edges_[kBottom];
  }
  std::array<double, kWallCount> bounds() const override { return edges_; }
  bool contains(Vec2 x) const override {
    return x.x >= edges_[kLeft] && x.x <= edges_[kRight] && x.y >= edges_[kBottom] &&
           x.y <= edges_[kTop];
  }
  std::string describe() const override {
    std::ostringstream os;
    os << "x " << edges_[kLeft] << " to " << edges_[kRight] << ", y " << edges_[kBottom] << " to "
       << edges_[kTop];
    return os.str();
  }
  // Compressive stress of a face: its contacts' force along the outward normal over its length.
  double face_stress(int side, double t) const {
    const double outward = side == kLeft || side == kBottom ? -1.0 : 1.0;
    const double along = side <= kRight ? force_[side].x : force_[side].y;
    return outward * along / (face_length(side <= kRight ? kPairX : kPairY) * t);
  }
  double axis_stress(int axis, double t) const override {
    const int a = axis == kPairX ? kLeft : kBottom;
    return 0.5 * (face_stress(a, t) + face_stress(a + 1, t));
  }
  double axis_spring_stress(int axis, double t) const override { return axis_stress(axis, t); }
  double axis_total_stress(int axis, double t) const override { return axis_stress(axis, t); }
  int axis_contacts(int axis) const override {
    const int a = axis == kPairX ? kLeft : kBottom;
    return contacts_[a] + contacts_[a + 1];
  }
  Vec2 face_force(int side) const override { return force_[side]; }
  int face_contacts(int side) const override { return contacts_[side]; }
  double face_length(int axis) const override { return extent(axis == kPairX ? kPairY : kPairX); }
  void set_outward_speed(int axis, double v) override {
    const int a = axis == kPairX ? kLeft : kBottom;
    velocity_[a] = -v;
    velocity_[a + 1] = v;
  }
  std::array<double, kWallCount> face_velocities() const override { return velocity_; }
  void set_face_velocities(const std::array<double, kWallCount>& v) override { velocity_ = v; }
  double extent_after(int axis, double dt) const override {
    const int a = axis == kPairX ? kLeft : kBottom;
    return (edges_[a + 1] + velocity_[a + 1] * dt) - (edges_[a] + velocity_[a] * dt);
  }
  VelocityField imposed_field() const override {
    VelocityField f;
    f.centre = {0.5 * (edges_[kLeft] + edges_[kRight]), 0.5 * (edges_[kBottom] + edges_[kTop])};
    f.centre_velocity = {0.5 * (velocity_[kLeft] + velocity_[kRight]),
                         0.5 * (velocity_[kBottom] + velocity_[kTop])};
    f.rate_x = (velocity_[kRight] - velocity_[kLeft]) / extent(kPairX);
    f.rate_y = (velocity_[kTop] - velocity_[kBottom]) / extent(kPairY);
    return f;
  }
  void move(double dt) override {
    for (int s = 0; s < kWallCount; ++s) edges_[s] += velocity_[s] * dt;
  }
  bool within_reach(Vec2 x, double r) const override {
    return x.x - edges_[kLeft] < r || edges_[kRight] - x.x < r || x.y - edges_[kBottom] < r ||
           edges_[kTop] - x.y < r;
  }
  double normal_stiffness() const override { return kn_; }
  void particle_contacts(const Particles& p, std::size_t i, const std::vector<Material>&,
                         const ContactSettings&, const VelocityField&, double, bool update_history,
                         double* history, Vec2& force, double& torque,
                         std::vector<WallContact>& out, WallForceStats& stats) const override {
    const Vec2 x = p.position[i];
    const double r = p.radius[i];
    const double gap[kWallCount] = {x.x - edges_[kLeft], edges_[kRight] - x.x,
                                    x.y - edges_[kBottom], edges_[kTop] - x.y};
    const Vec2 inward[kWallCount] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int s = 0; s < kWallCount; ++s) {
      if (update_history) history[s] = 0.0;
      if (gap[s] >= r) continue;
      const double depth = r - gap[s];
      const Vec2 f = inward[s] * (kn_ * depth);
      const Vec2 point = x - inward[s] * gap[s];  // on the face, below the centroid: no torque
      force += f;
      torque += cross(point - x, f);
      out.push_back({static_cast<int>(i), s, f, point, 0.0});
      if (depth / r > stats.max_depth_ratio) {
        stats.max_depth_ratio = depth / r;
        stats.worst_particle = static_cast<int>(i);
        stats.worst_wall = s;
      }
    }
  }
  void collect_contacts() override {
    force_.fill(Vec2{});
    contacts_.fill(0);
    for (const WallContact& c : touching) {
      force_[c.side] -= c.force;
      ++contacts_[c.side];
    }
  }
  void set_term_forces(const std::array<double, kWallCount>&) override {}

private:
  std::array<double, kWallCount> edges_;
  double kn_;
  std::array<double, kWallCount> velocity_{};
  std::array<Vec2, kWallCount> force_{};
  std::array<int, kWallCount> contacts_{};
};

}  // namespace

TEST(BoundaryKind, ASampleConsolidatesAgainstABoxThatIsNotWalls) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 120, 3);  // placed in a wall box, then given the circle box
  const std::array<double, kWallCount> edges = sim.walls().bounds();
  sim.set_boundary(std::make_unique<CircleBox>(edges, 2e8));
  EXPECT_THROW(sim.walls(), Error) << "what needs walls says so";
  const double pressure = 100e3;
  ASSERT_TRUE(consolidate(sim, pressure));
  const Boundary& box = sim.boundary();
  EXPECT_STREQ(box.kind(), "circle box");
  // The servo brought both axes to the target and the sample to rest.
  EXPECT_NEAR(pair_stress(box, kPairX, sim.thickness()), pressure, 0.01 * pressure);
  EXPECT_NEAR(pair_stress(box, kPairY, sim.thickness()), pressure, 0.01 * pressure);
  EXPECT_LT(unbalanced_force_ratio(sim), 0.01);
  EXPECT_LT(box.area(), edges[kRight] * edges[kTop]) << "the faces moved in";
  // At rest the grains' own stress is the box's (to the overlap depth over the sample size).
  const Stress2 inside = love_weber_stress(sim);
  EXPECT_NEAR(inside.xx, pressure, 0.02 * pressure);
  EXPECT_NEAR(inside.yy, pressure, 0.02 * pressure);
  // And exactly: Love-Weber + dynamic = the moment of the box's contact forces about its centre.
  const Stress2 dynamic = dynamic_stress(sim);
  const Vec2 centre = box.imposed_field().centre;
  double moment_xx = 0.0, moment_yy = 0.0;
  for (const WallContact& c : box.touching) {
    moment_xx -= c.force.x * (c.point.x - centre.x);
    moment_yy -= c.force.y * (c.point.y - centre.y);
  }
  const double volume = box.area() * sim.thickness();
  EXPECT_NEAR(inside.xx + dynamic.xx, moment_xx / volume, 1e-9 * pressure);
  EXPECT_NEAR(inside.yy + dynamic.yy, moment_yy / volume, 1e-9 * pressure);
  EXPECT_GT(void_ratio(sim), 0.0);
}
