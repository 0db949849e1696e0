#include "boundary/walls.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/overlap.hpp"

namespace polydem {

const char* wall_name(int side) {
  static const char* names[kWallCount] = {"left", "right", "bottom", "top"};
  return names[side];
}

Vec2 Walls::inward_normal(int side) {
  switch (side) {
    case kLeft:
      return {1.0, 0.0};
    case kRight:
      return {-1.0, 0.0};
    case kBottom:
      return {0.0, 1.0};
    default:
      return {0.0, -1.0};
  }
}

Vec2 Walls::point(int side) const {
  return side <= kRight ? Vec2{position[side], 0.0} : Vec2{0.0, position[side]};
}

double Walls::length(int side) const { return side <= kRight ? height() : width(); }

double Walls::stress(int side, double thickness) const {
  // The force on the wall points out of the sample: compression is positive.
  const double normal_force = -dot(force[side], inward_normal(side));
  return normal_force / (length(side) * thickness);
}

VelocityField Walls::imposed_field() const {
  VelocityField f;
  if (!active || !(width() > 0.0) || !(height() > 0.0)) return f;
  f.centre = {0.5 * (position[kLeft] + position[kRight]),
              0.5 * (position[kBottom] + position[kTop])};
  f.centre_velocity = {0.5 * (velocity[kLeft] + velocity[kRight]),
                       0.5 * (velocity[kBottom] + velocity[kTop])};
  f.rate_x = (velocity[kRight] - velocity[kLeft]) / width();
  f.rate_y = (velocity[kTop] - velocity[kBottom]) / height();
  return f;
}

double Walls::water_stress(int side, double thickness) const {
  // The axis points into the sample for the left and bottom walls, out of it for the others.
  const double inward_axis = (side == kLeft || side == kBottom) ? 1.0 : -1.0;
  return -water[side] * inward_axis / (length(side) * thickness);
}

void Walls::move(double dt) {
  for (int s = 0; s < kWallCount; ++s) position[s] += velocity[s] * dt;
}

// ---------------------------------------------------------------- the Boundary interface

namespace {
int first_side(int axis) { return axis == kPairX ? kLeft : kBottom; }
}  // namespace

bool Walls::contains(Vec2 x) const {
  return !(x.x < position[kLeft] || x.x > position[kRight] || x.y < position[kBottom] ||
           x.y > position[kTop]);
}

std::string Walls::describe() const {
  std::ostringstream os;
  os << "x " << position[kLeft] << " to " << position[kRight] << ", y " << position[kBottom]
     << " to " << position[kTop];
  return os.str();
}

double Walls::axis_stress(int axis, double thickness) const {
  const int a = first_side(axis);
  return 0.5 * (stress(a, thickness) + stress(a + 1, thickness));
}

double Walls::axis_spring_stress(int axis, double thickness) const {
  const int a = first_side(axis);
  return 0.5 * (spring_stress(a, thickness) + spring_stress(a + 1, thickness));
}

double Walls::axis_total_stress(int axis, double thickness) const {
  const int a = first_side(axis);
  return 0.5 * (total_stress(a, thickness) + total_stress(a + 1, thickness));
}

int Walls::axis_contacts(int axis) const {
  const int a = first_side(axis);
  return contacts[a] + contacts[a + 1];
}

void Walls::set_outward_speed(int axis, double outward_speed) {
  const int a = first_side(axis);
  velocity[a] = -outward_speed;     // left / bottom: outward is -x / -y
  velocity[a + 1] = outward_speed;  // right / top
}

double Walls::extent_after(int axis, double dt) const {
  const int a = first_side(axis);
  return (position[a + 1] + velocity[a + 1] * dt) - (position[a] + velocity[a] * dt);
}

void Walls::collect_contacts() { collect_wall_forces(*this); }

// ---------------------------------------------------------------- contacts

void particle_wall_contacts(const Particles& p, std::size_t i,
                            const std::vector<Material>& materials, const ContactSettings& settings,
                            const VelocityField& field, double dt, bool update_history,
                            const Walls& walls, double* history, Vec2& force, double& torque,
                            std::vector<WallContact>& out, WallForceStats& stats) {
  const Vec2 x = p.position[i];
  const double r = p.radius[i];
  // Most particles are further than their bounding radius from every wall (the step loop
  // tests that inline before calling; a direct caller gets the same answer here).
  if (!walls.within_reach(x, r)) {
    if (update_history) history[0] = history[1] = history[2] = history[3] = 0.0;
    return;
  }
  // Distance of the centroid from each wall line, inside positive.
  const bool relative_dashpot =
      settings.damping == Damping::Viscous && settings.frame == DampingFrame::Relative;
  const double gap[kWallCount] = {x.x - walls.position[kLeft], walls.position[kRight] - x.x,
                                  x.y - walls.position[kBottom], walls.position[kTop] - x.y};
  for (int s = 0; s < kWallCount; ++s) {
    double& ft = history[s];
    const Vec2 inward = Walls::inward_normal(s);
    const Vec2 wall_point = walls.point(s);
    Overlap ov;
    if (gap[s] >= r ||
        !halfplane_overlap(p.outline(i), p.vertex_count(i), wall_point, inward, ov)) {
      if (update_history) ft = 0.0;
      continue;
    }
    const Material& m = materials[p.material[i]];
    PairProperties props;
    props.kn = walls.kn >= 0.0 ? walls.kn : m.kn;
    props.ks = walls.ks >= 0.0 ? walls.ks : m.ks;
    props.friction = walls.friction >= 0.0 ? walls.friction : m.friction;
    if (settings.normal == NormalLaw::Energy)
      props.reference_length = mean_edge_length(p.outline(i), p.vertex_count(i));
    ContactSettings wall_settings = settings;
    wall_settings.friction_override = -1.0;  // the wall keeps its own friction
    const Vec2 wall_velocity =
        s <= kRight ? Vec2{walls.velocity[s], 0.0} : Vec2{0.0, walls.velocity[s]};
    const BodyMotion a{x, p.velocity[i], p.omega[i]};
    const BodyMotion b{ov.centroid, wall_velocity, 0.0};
    // The field at the wall moves with the wall (along its normal, all the dashpot sees).
    const Vec2 field_relative = relative_dashpot ? field.at(x) - wall_velocity : Vec2{};
    const ContactResult res =
        contact_force(ov, a, b, props, wall_settings, p.mass[i], ft, dt, field_relative);
    if (update_history) ft = res.tangential_force;
    force += res.force_on_a;
    torque += cross(res.point - x, res.force_on_a);
    out.push_back({static_cast<int>(i), s, res.force_on_a, res.point, res.dashpot_force});
    const double ratio = (ov.chord > 0.0 ? ov.area / ov.chord : 0.0) / r;
    if (ratio > stats.max_depth_ratio) {
      stats.max_depth_ratio = ratio;
      stats.worst_particle = static_cast<int>(i);
      stats.worst_wall = s;
    }
  }
}

void collect_wall_forces(Walls& walls) {
  walls.force.fill(Vec2{});
  walls.contacts.fill(0);
  walls.dashpot.fill(0.0);
  for (const WallContact& c : walls.touching) {
    walls.force[c.side] -= c.force;
    walls.dashpot[c.side] += c.dashpot;
    ++walls.contacts[c.side];
  }
}

}  // namespace polydem
