#pragma once
// The box a sample lives in, as the laboratory (its stages and the servo), the measurements
// (stresses, strains, void ratio) and the step loop (the particles' contacts with it) see it:
// an extent and a stress along each of the two axes, faces that the stages move, a homogeneous
// deformation it imposes, and its contacts with the grains. Four servo walls (boundary/walls.hpp)
// are today's instance; a periodic cell or a flexible membrane would be others, behind the same
// interface (Simulation::set_boundary). The pore network of the cylinder method is built along
// walls and asks for them (Simulation::walls).
//
// Axes: kPairX (the faces normal to x: left and right) and kPairY (bottom and top). A face's
// stress is compressive positive; the stress of an axis is the mean of its two faces'.
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "physics/contact_law.hpp"
#include "physics/damping.hpp"
#include "physics/material.hpp"

namespace polydem {

enum WallSide : int { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3 };
constexpr int kWallCount = 4;                    // faces of a box, in WallSide order
enum WallPair : int { kPairX = 0, kPairY = 1 };  // left/right, bottom/top
const char* wall_name(int side);

// One particle-boundary contact of the last force evaluation, in particle order.
struct WallContact {
  int particle = 0;
  int side = 0;          // the face (WallSide)
  Vec2 force;            // on the particle, N
  Vec2 point;            // force point (overlap centroid)
  double dashpot = 0.0;  // the normal dashpot's part of the force on the face, N (compressive > 0)
};

struct WallForceStats {
  double max_depth_ratio = 0.0;
  int worst_particle = -1;
  int worst_wall = -1;
};

class Boundary {
public:
  virtual ~Boundary() = default;
  virtual const char* kind() const = 0;
  // A copy (a Simulation's boundary is owned through this interface).
  virtual std::unique_ptr<Boundary> clone() const = 0;
  // Whether there is a box: without one nothing confines the particles and the laboratory and
  // the stresses refuse to run.
  virtual bool present() const = 0;

  // ---- geometry ----
  // The sample's extent along an axis (m): its width (kPairX) and height (kPairY).
  virtual double extent(int axis) const = 0;
  double width() const { return extent(kPairX); }
  double height() const { return extent(kPairY); }
  // The area of the sample (m^2), width * height.
  double area() const { return width() * height(); }
  // The box's edges: x of its left and right, y of its bottom and top (m, WallSide order).
  virtual std::array<double, kWallCount> bounds() const = 0;
  // Whether a grain's centroid at x lies inside the box, and the box in words, for messages.
  virtual bool contains(Vec2 x) const = 0;
  virtual std::string describe() const = 0;

  // ---- stresses of the last force evaluation (Pa, compressive positive) ----
  // The mean over the two faces normal to `axis` of: the contacts' stress, its springs' part
  // (without the contacts' dashpots), and the contacts' plus the force terms' (the total stress
  // with pore water); t the thickness.
  virtual double axis_stress(int axis, double t) const = 0;
  virtual double axis_spring_stress(int axis, double t) const = 0;
  virtual double axis_total_stress(int axis, double t) const = 0;
  // The contacts on both faces normal to `axis`, and a face's length (its extent across it).
  virtual int axis_contacts(int axis) const = 0;
  // The contacts' force on each face (N) and their number, of the last force evaluation.
  virtual Vec2 face_force(int side) const = 0;
  virtual int face_contacts(int side) const = 0;
  virtual double face_length(int axis) const = 0;

  // ---- motion (the stages set it between steps; the step moves the faces) ----
  // Both faces normal to `axis` move out of the sample at `outward_speed` (m/s; negative: in).
  virtual void set_outward_speed(int axis, double outward_speed) = 0;
  // Each face's velocity along its axis (m/s, WallSide order), to keep and put back (`shear
  // resume strain`).
  virtual std::array<double, kWallCount> face_velocities() const = 0;
  virtual void set_face_velocities(const std::array<double, kWallCount>& velocity) = 0;
  void stop() { set_face_velocities({}); }
  // The extent along `axis` after a step of dt at the current velocities.
  virtual double extent_after(int axis, double dt) const = 0;
  // The homogeneous deformation the faces impose: centre, its velocity, the strain rates
  // (physics/damping.hpp); at rest when inactive.
  virtual VelocityField imposed_field() const = 0;
  virtual void move(double dt) = 0;

  // ---- contacts with the particles (the step's particle pass) ----
  // The normal stiffness of its contacts (N/m; negative: each particle's material's), for the
  // time step and the servo's gain.
  virtual double normal_stiffness() const = 0;
  // A particle of bounding radius r at x can touch the box (most cannot: the pass skips them).
  virtual bool within_reach(Vec2 x, double r) const = 0;
  // The contacts of particle i with the box: adds their forces to (force, torque), advances the
  // particle's kWallCount tangential histories history[0..] (when update_history; a face it
  // does not touch gets 0), appends one WallContact per touching face, in face order, to `out`,
  // and updates `stats` (the first deepest, as a serial loop would). Reads the box only, so
  // different particles can be done on different threads; `field` is imposed_field(), for a
  // dashpot in the relative frame.
  virtual void particle_contacts(const Particles& p, std::size_t i,
                                 const std::vector<Material>& materials,
                                 const ContactSettings& settings, const VelocityField& field,
                                 double dt, bool update_history, double* history, Vec2& force,
                                 double& torque, std::vector<WallContact>& out,
                                 WallForceStats& stats) const = 0;
  // The per-face totals of the last evaluation from `touching`, summed in its order; and the
  // force terms' force on each face along its axis (N, +x for left and right, +y for bottom and
  // top: the pore water's).
  virtual void collect_contacts() = 0;
  virtual void set_term_forces(const std::array<double, kWallCount>& force) = 0;

  // The contacts themselves (for measurements and dumps) and the tangential history of each
  // particle and face, tangential[kWallCount * i + side]: state of every box.
  std::vector<WallContact> touching;
  std::vector<double> tangential;
};

}  // namespace polydem
