// The Simulation's model, state and components: what commands and restart readers change, each
// change through a function that keeps the invariants (sim/simulation.hpp).
#include <algorithm>
#include <string>
#include <utility>

#include "sim/gravity.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem {

Simulation::Simulation(Log& log) : log_(&log) { set_walls(Walls{}); }
Simulation::~Simulation() = default;

void Simulation::clear() {
  Log* log = log_;
  thickness_ = 1.0;
  contact_ = ContactSettings{};
  shapes_.clear();
  materials_.clear();
  particles_.clear();
  forces_.clear();
  set_walls(Walls{});
  lab_ = Laboratory{};
  contacts_.clear();
  grid_ = NeighborGrid{};
  for (int k = 0; k < 2; ++k) {
    term_force_[k].clear();
    term_torque_[k].clear();
  }
  rng_ = Random{};
  step_ = 0;
  time_ = 0.0;
  dt_fixed_ = 0.0;
  dt_safety_ = 0.1;
  dt_auto_ = true;
  dt_ = 0.0;
  max_depth_ratio_ = 0.0;
  max_depth_ratio_allowed_ = 0.5;
  sort_every_ = kDefaultSortEvery;
  sort_bin_ = 0.0;
  progress_interval_ = 5.0;
  split_ = WorkSplit{};
  part_results_.clear();
  moved_beyond_skin_ = true;
  too_fast_ = -1;
  writers_.clear();
  log_ = log;
}

// ---------------------------------------------------------------- model

void Simulation::set_thickness(double t) {
  throw_if(check_thickness(t));
  if (!particles_.empty()) throw Error("thickness must be set before particles are created");
  thickness_ = t;
}

void Simulation::set_contact(const ContactSettings& settings) {
  throw_if(check_contact_settings(settings));
  contact_ = settings;
}

int Simulation::find_shape(const std::string& name) const {
  for (std::size_t k = 0; k < shapes_.size(); ++k)
    if (shapes_[k].name == name) return static_cast<int>(k);
  return -1;
}

int Simulation::find_material(const std::string& name) const {
  for (std::size_t k = 0; k < materials_.size(); ++k)
    if (materials_[k].name == name) return static_cast<int>(k);
  return -1;
}

void Simulation::add_shape(Shape shape) {
  const int k = find_shape(shape.name);
  if (k < 0) {
    shapes_.push_back(std::move(shape));
    return;
  }
  if (std::find(particles_.shape.begin(), particles_.shape.end(), k) != particles_.shape.end())
    throw Error("shape '" + shape.name + "' is already used by particles and cannot be redefined");
  shapes_[k] = std::move(shape);
}

void Simulation::add_material(Material material) {
  throw_if(check_material(material));
  const int k = find_material(material.name);
  if (k < 0)
    materials_.push_back(std::move(material));
  else
    materials_[k] = std::move(material);
}

void Simulation::restore_model(double thickness, const ContactSettings& contact) {
  throw_if(check_thickness(thickness));
  throw_if(check_contact_settings(contact));
  thickness_ = thickness;
  contact_ = contact;
}

void Simulation::restore_shapes(std::vector<Shape> shapes) { shapes_ = std::move(shapes); }

void Simulation::restore_materials(std::vector<Material> materials) {
  materials_ = std::move(materials);
}

// ---------------------------------------------------------------- state

std::size_t Simulation::add_particle(int shape, int material, Vec2 position, double angle) {
  if (shape < 0 || shape >= static_cast<int>(shapes_.size())) throw Error("no such shape");
  if (material < 0 || material >= static_cast<int>(materials_.size()))
    throw Error("no such material");
  const long id = static_cast<long>(particles_.size()) + 1;
  throw_if(check_particle_placement(*boundary_, position, angle, id));
  const double rho_t = materials_[material].density * thickness_;
  throw_if(
      check_particle_inertia(rho_t * shapes_[shape].area, rho_t * shapes_[shape].polar_moment, id));
  discard_geometry_terms("a particle was added");
  grid_.invalidate();
  const std::size_t index = particles_.add(
      shapes_[shape], shape, material, materials_[material].density, thickness_, position, angle);
  // The box's tangential histories are one row per particle once a step has made them: the new
  // particle touches no face yet. So the state is complete (a restart of it reads back) at once,
  // not only after the next step.
  std::vector<double>& history = boundary_->tangential;
  if (!history.empty()) history.resize(kWallCount * particles_.size(), 0.0);
  return index;
}

void Simulation::place_particle(std::size_t i, Vec2 position, double angle) {
  if (i >= particles_.size()) throw Error("no such particle");
  throw_if(check_particle_placement(*boundary_, position, angle, particles_.id[i]));
  if (!(position == particles_.position[i]) || angle != particles_.angle[i])
    discard_geometry_terms("a particle was moved or turned outside the step");
  // A turn keeps the bounding circle, and with it the neighbour list.
  if (!(position == particles_.position[i])) grid_.invalidate();
  particles_.position[i] = position;
  particles_.angle[i] = angle;
  particles_.update_outline(i, shapes_[particles_.shape[i]]);
}

void Simulation::set_particle_motion(std::size_t i, Vec2 velocity, double omega) {
  if (i >= particles_.size()) throw Error("no such particle");
  throw_if(check_particle_motion(velocity, omega, particles_.id[i]));
  particles_.velocity[i] = velocity;
  particles_.omega[i] = omega;
}

void Simulation::restore_particles(Particles particles) {
  particles_ = std::move(particles);
  update_outlines();
  grid_.invalidate();
}

void Simulation::set_boundary(std::unique_ptr<Boundary> boundary) {
  if (!boundary) throw Error("internal: no boundary");
  discard_geometry_terms("the box was replaced");
  boundary_ = std::move(boundary);
  walls_ = dynamic_cast<Walls*>(boundary_.get());
}

void Simulation::set_walls(const Walls& walls) { set_boundary(std::make_unique<Walls>(walls)); }

void Simulation::restore_walls(const Walls& walls) {
  boundary_ = std::make_unique<Walls>(walls);
  walls_ = static_cast<Walls*>(boundary_.get());
}

const Walls& Simulation::walls() const {
  if (!walls_)
    throw Error(std::string("this needs a box of four walls, not a ") + boundary_->kind() +
                " boundary");
  return *walls_;
}

void Simulation::restore_contacts(ContactList contacts) {
  contacts_ = std::move(contacts);
  grid_.invalidate();
}

void Simulation::set_neighbor_skin(double skin) {
  grid_ = NeighborGrid{};
  grid_.set_skin(skin);
}

void Simulation::restore_clock(long step, double time) {
  if (step < 0) throw Error("the step counter must not be negative");
  step_ = step;
  time_ = time;
}

void Simulation::set_max_depth_ratio_allowed(double ratio) {
  if (!(ratio > 0.0))
    throw Error(
        "the guard on overlap depths must be a positive fraction of a grain's radius (got " +
        value_text(ratio) + ")");
  max_depth_ratio_allowed_ = ratio;
}

void Simulation::set_sort(long every, double bin) {
  if (every < 0) throw Error("the sort interval must be 0 (never) or positive");
  if (!(bin >= 0.0) || !std::isfinite(bin))
    throw Error("the sort bin must be 0 or positive and finite (got " + value_text(bin) + ")");
  sort_every_ = every;
  sort_bin_ = bin;
}

// ---------------------------------------------------------------- components

void Simulation::add_force(std::unique_ptr<ForceTerm> term) {
  for (auto& t : forces_) {
    if (t->kind() == term->kind()) {
      t = std::move(term);
      return;
    }
  }
  forces_.push_back(std::move(term));
}

bool Simulation::remove_force(const std::string& kind) {
  const auto it = std::find_if(forces_.begin(), forces_.end(),
                               [&](const auto& t) { return t->kind() == kind; });
  if (it == forces_.end()) return false;
  forces_.erase(it);
  return true;
}

bool Simulation::discard_geometry_terms(const std::string& cause) {
  bool removed = false;
  for (auto it = forces_.begin(); it != forces_.end();) {
    if (!(*it)->made_for_the_geometry()) {
      ++it;
      continue;
    }
    log_->line("the " + (*it)->kind() + " force term is discarded: " + cause +
               ", and it was made for the old grains and box");
    it = forces_.erase(it);
    removed = true;
  }
  if (removed && lab_.shearing && lab_.shear_drainage == Drainage::Cylinder) {
    lab_.shearing = false;  // its water is gone: the shear cannot go on
  }
  if (removed && lab_.cyclic.running && lab_.shear_drainage == Drainage::Cylinder)
    lab_.cyclic.running = false;  // nor the cyclic test
  return removed;
}

ForceTerm* Simulation::find_force(const std::string& kind) const {
  for (const auto& t : forces_)
    if (t->kind() == kind) return t.get();
  return nullptr;
}

void Simulation::set_gravity(Vec2 acceleration) {
  throw_if(check_gravity(acceleration));
  if (acceleration.x == 0.0 && acceleration.y == 0.0)
    remove_force(Gravity::kKind);
  else
    add_force(std::make_unique<Gravity>(acceleration));
}

Vec2 Simulation::gravity() const {
  const Gravity* g = find_force<Gravity>();
  return g ? g->acceleration() : Vec2{};
}

void Simulation::add_writer(std::unique_ptr<Writer> writer) {
  for (auto& w : writers_) {
    if (w->id() == writer->id()) {
      w = std::move(writer);
      return;
    }
  }
  writers_.push_back(std::move(writer));
}

bool Simulation::remove_writer(const std::string& id) {
  const auto it =
      std::find_if(writers_.begin(), writers_.end(), [&](const auto& w) { return w->id() == id; });
  if (it == writers_.end()) return false;
  writers_.erase(it);
  return true;
}

Writer* Simulation::find_writer(const std::string& id) const {
  for (const auto& w : writers_)
    if (w->id() == id) return w.get();
  return nullptr;
}

}  // namespace polydem
