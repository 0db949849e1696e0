// Restart sections of the dynamic state. The state between two steps of the central-difference
// loop is (x, angle, v, omega, tangential histories, wall positions and velocities, clock):
// with these restored exactly, the next step computes exactly what the uninterrupted run
// computes (forces, contact flags and outlines are recomputed from them).
#include "io/restart_state_sections.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <utility>

#include "io/restart_checks.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

std::vector<double> flatten(const std::vector<Vec2>& values) {
  std::vector<double> out;
  out.reserve(2 * values.size());
  for (const Vec2& v : values) {
    out.push_back(v.x);
    out.push_back(v.y);
  }
  return out;
}

std::vector<Vec2> read_vec2(const RestartGroup& g, const std::string& name, std::size_t rows) {
  const std::vector<double> flat = g.read_doubles(name, 2, rows);
  std::vector<Vec2> out(rows);
  for (std::size_t k = 0; k < rows; ++k) out[k] = {flat[2 * k], flat[2 * k + 1]};
  return out;
}

std::vector<std::int64_t> widen(const std::vector<int>& values) {
  return std::vector<std::int64_t>(values.begin(), values.end());
}

// Number of particles of the file (for the sections that index particles).
std::size_t particle_count(const RestartGroup& g) {
  return g.root().group("particles").rows("position");
}

// ---------------------------------------------------------------- /particles

void write_particles(const Simulation& sim, const RestartGroup& g) {
  const Particles& p = sim.particles();
  // Rows in storage order (which the contacts' i and j refer to), with each particle's id.
  g.write_integers("id", widen(p.id));
  g.write_integers("shape", widen(p.shape));
  g.write_integers("material", widen(p.material));
  g.write_doubles("mass", p.mass, 1, "kg");
  g.write_doubles("inertia", p.inertia, 1, "kg m^2");
  g.write_doubles("radius", p.radius, 1, "m");
  g.write_doubles("position", flatten(p.position), 2, "m");
  g.write_doubles("angle", p.angle, 1, "rad");
  g.write_doubles("velocity", flatten(p.velocity), 2, "m/s");
  g.write_doubles("omega", p.omega, 1, "rad/s");
}

struct ParticleRecord {
  std::vector<std::int64_t> id, shape, material;
  std::vector<double> mass, inertia, radius, angle, omega;
  std::vector<Vec2> position, velocity;
};

// The box of /walls, to check the particles against; inactive when the walls are, or when
// their positions are bad (the /walls section reports those).
Walls stored_box(const RestartGroup& root) {
  Walls w;
  const RestartGroup walls = root.group("walls");
  const std::vector<double> position = walls.read_doubles("position", 1, kWallCount);
  std::copy(position.begin(), position.end(), w.position.begin());
  w.active = walls.get_integer("active") != 0 && !check_wall_box(w.position);
  return w;
}

// Each particle's shape and material exist; its placement and motion are finite; its mass,
// moment of inertia and bounding radius are those of its shape and material (as `add` makes
// them).
void check_particle_records(const RestartGroup& g, const ParticleRecord& r) {
  const RestartGroup root = g.root();
  const RestartGroup shapes = root.group("shapes");
  const RestartGroup materials = root.group("materials");
  const std::vector<double> area = shapes.read_doubles("area", 1);
  const std::vector<double> polar_moment = shapes.read_doubles("polar_moment", 1, area.size());
  const std::vector<double> radius = shapes.read_doubles("radius", 1, area.size());
  const std::vector<double> density = materials.read_doubles("density", 1);
  const double thickness = root.group("model").get_double("thickness");
  const Walls walls = stored_box(root);
  for (std::size_t i = 0; i < r.position.size(); ++i) {
    const std::string who = "particle " + std::to_string(r.id[i]);
    if (r.shape[i] < 0 || r.shape[i] >= static_cast<std::int64_t>(area.size()))
      g.fail("shape", who + " has no valid shape");
    if (r.material[i] < 0 || r.material[i] >= static_cast<std::int64_t>(density.size()))
      g.fail("material", who + " has no valid material");
    refuse(g, check_particle_placement(walls, r.position[i], r.angle[i], r.id[i]));
    refuse(g, check_particle_motion(r.velocity[i], r.omega[i], r.id[i]));
    const auto s = static_cast<std::size_t>(r.shape[i]);
    const double rho_t = density[static_cast<std::size_t>(r.material[i])] * thickness;
    const struct {
      const char* field;
      double value, expected;
    } derived[] = {{"mass", r.mass[i], rho_t * area[s]},
                   {"inertia", r.inertia[i], rho_t * polar_moment[s]},
                   {"radius", r.radius[i], radius[s]}};
    for (const auto& d : derived)
      if (!(d.value > 0.0) || !std::isfinite(d.value) || !agrees(d.value, d.expected))
        g.fail(d.field, who + ": " + d.field + " " + value_text(d.value) +
                            " is not that of its shape and material (" + value_text(d.expected) +
                            ")");
  }
}

RestartInstall read_particles(const RestartGroup& g) {
  const std::size_t n = g.rows("position");
  auto r = std::make_shared<ParticleRecord>();
  // Files written before particles were sorted in storage have no ids: row i is id i + 1.
  if (g.has("id")) {
    r->id = g.read_integers("id", 1, n);
  } else {
    r->id.resize(n);
    for (std::size_t i = 0; i < n; ++i) r->id[i] = static_cast<std::int64_t>(i) + 1;
  }
  std::vector<std::uint8_t> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t id = r->id[i];
    if (id < 1 || id > static_cast<std::int64_t>(n) || seen[static_cast<std::size_t>(id - 1)])
      g.fail("id", "row " + std::to_string(i + 1) + ": the ids are not a permutation of 1 to " +
                       std::to_string(n));
    seen[static_cast<std::size_t>(id - 1)] = 1;
  }
  r->shape = g.read_integers("shape", 1, n);
  r->material = g.read_integers("material", 1, n);
  r->mass = g.read_doubles("mass", 1, n);
  r->inertia = g.read_doubles("inertia", 1, n);
  r->radius = g.read_doubles("radius", 1, n);
  r->position = read_vec2(g, "position", n);
  r->angle = g.read_doubles("angle", 1, n);
  r->velocity = read_vec2(g, "velocity", n);
  r->omega = g.read_doubles("omega", 1, n);
  check_particle_records(g, *r);
  return [r](Simulation& sim) {
    // Through Particles::add (so that every array, present and future, gets its size and
    // default), then the stored exact values over the recomputed ones.
    Particles p;
    for (std::size_t i = 0; i < r->position.size(); ++i) {
      const int shape = static_cast<int>(r->shape[i]);
      const int material = static_cast<int>(r->material[i]);
      p.add(sim.shapes()[shape], shape, material, sim.materials()[material].density,
            sim.thickness(), r->position[i], r->angle[i]);
      p.id[i] = static_cast<int>(r->id[i]);
      p.mass[i] = r->mass[i];
      p.inertia[i] = r->inertia[i];
      p.radius[i] = r->radius[i];
      p.velocity[i] = r->velocity[i];
      p.omega[i] = r->omega[i];
    }
    sim.restore_particles(std::move(p));
  };
}

// ---------------------------------------------------------------- /contacts

void write_contacts(const Simulation& sim, const RestartGroup& g) {
  const ContactList& c = sim.contacts();
  std::vector<std::int64_t> first, second;
  std::vector<double> tangential;
  for (std::size_t k = 0; k < c.size(); ++k) {
    // Touching pairs carry the history; a pair with a history is touching (the history of an
    // open contact is reset), but keep both tests so nothing stored is ever lost.
    const bool touching = k < c.touching.size() && c.touching[k];
    if (!touching && c.tangential[k] == 0.0) continue;
    first.push_back(c.pairs[k].i);
    second.push_back(c.pairs[k].j);
    tangential.push_back(c.tangential[k]);
  }
  g.write_integers("i", first);
  g.write_integers("j", second);
  g.write_doubles("tangential", tangential, 1, "N");
}

RestartInstall read_contacts(const RestartGroup& g) {
  const std::vector<std::int64_t> first = g.read_integers("i");
  const std::size_t m = first.size();
  const std::vector<std::int64_t> second = g.read_integers("j", 1, m);
  std::vector<double> tangential = g.read_doubles("tangential", 1, m);
  require_finite(g, "tangential", tangential);
  const auto n = static_cast<std::int64_t>(particle_count(g));
  std::vector<PairIndex> pairs(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (first[k] < 0 || first[k] >= n)
      g.fail("i", "contact " + std::to_string(k + 1) + " has invalid particle indices");
    if (second[k] <= first[k] || second[k] >= n)
      g.fail("j", "contact " + std::to_string(k + 1) + " has invalid particle indices");
    pairs[k] = {static_cast<std::int32_t>(first[k]), static_cast<std::int32_t>(second[k])};
    // The merge of ContactList::replace_pairs needs the list sorted by (i, j).
    if (k > 0 && !(pairs[k - 1] < pairs[k])) g.fail("i", "contacts are not sorted by (i, j)");
  }
  return [pairs = std::move(pairs), tangential = std::move(tangential)](Simulation& sim) {
    // replace_pairs sizes the arrays of the last evaluation (all open until the next step);
    // then the stored histories. The first neighbour rebuild merges them into its fresh list.
    std::vector<PairIndex> fresh = pairs;
    ContactList contacts;
    contacts.replace_pairs(fresh);
    contacts.tangential = tangential;
    sim.restore_contacts(std::move(contacts));
  };
}

// ---------------------------------------------------------------- /walls

void write_walls(const Simulation& sim, const RestartGroup& g) {
  const Walls& w = sim.walls();
  g.set_integer("active", w.active ? 1 : 0);
  g.set_double("kn", w.kn);
  g.set_double("ks", w.ks);
  g.set_double("friction", w.friction);
  g.write_doubles("position", std::vector<double>(w.position.begin(), w.position.end()), 1, "m");
  g.write_doubles("velocity", std::vector<double>(w.velocity.begin(), w.velocity.end()), 1, "m/s");
  g.write_doubles("tangential", w.tangential, kWallCount, "N");
}

// Finite values; active walls make a box and have a contact stiffness (the particles are
// checked against the box in /particles).
void check_walls_record(const RestartGroup& g, const Walls& w) {
  require_finite(g, "position", std::vector<double>(w.position.begin(), w.position.end()));
  require_finite(g, "velocity", std::vector<double>(w.velocity.begin(), w.velocity.end()));
  require_finite(g, "tangential", w.tangential);
  if (!w.active) return;
  refuse(g, check_wall_box(w.position));
  refuse(g, check_wall_properties(w));
}

RestartInstall read_walls(const RestartGroup& g) {
  Walls w;
  w.active = g.get_integer("active") != 0;
  w.kn = g.get_double("kn");
  w.ks = g.get_double("ks");
  w.friction = g.get_double("friction");
  const std::vector<double> position = g.read_doubles("position", 1, kWallCount);
  const std::vector<double> velocity = g.read_doubles("velocity", 1, kWallCount);
  std::copy(position.begin(), position.end(), w.position.begin());
  std::copy(velocity.begin(), velocity.end(), w.velocity.begin());
  w.tangential = g.read_doubles("tangential", kWallCount);
  const std::size_t rows = w.tangential.size() / kWallCount;
  if (rows != 0 && rows != particle_count(g))
    g.fail("tangential", "expected one row per particle, found " + std::to_string(rows));
  check_walls_record(g, w);
  return [w = std::move(w)](Simulation& sim) { sim.restore_walls(w); };
}

// ---------------------------------------------------------------- /clock

void write_clock(const Simulation& sim, const RestartGroup& g) {
  g.set_integer("step", sim.step());
  g.set_double("time", sim.time());
  g.set_integer("timestep_is_auto", sim.timestep_is_auto() ? 1 : 0);
  g.set_double("timestep_safety", sim.timestep_safety());
  g.set_double("timestep_fixed", sim.timestep_fixed());
  // The storage sort happens at fixed steps: part of the clock, for bit-identical continuation.
  g.set_integer("sort_every", sim.sort_every());
  g.set_double("sort_bin", sim.sort_bin());
}

RestartInstall read_clock(const RestartGroup& g) {
  const std::int64_t step = g.get_integer("step");
  if (step < 0) g.fail("step", "negative step");
  const double time = g.get_double("time");
  const bool automatic = read_flag(g, "timestep_is_auto");
  const double safety = g.get_double("timestep_safety");
  const double fixed = g.get_double("timestep_fixed");
  // Absent from files written before the storage sort: the defaults.
  const std::int64_t sort_every =
      g.has_attribute("sort_every") ? g.get_integer("sort_every") : kDefaultSortEvery;
  const double sort_bin = g.has_attribute("sort_bin") ? g.get_double("sort_bin") : 0.0;
  if (sort_every < 0) g.fail("sort_every", "negative sort interval");
  if (!(time >= 0.0) || !std::isfinite(time))
    g.fail("time", "must be 0 or positive and finite (got " + value_text(time) + ")");
  refuse(g, check_timestep_settings(automatic, safety, fixed));
  if (!(sort_bin >= 0.0) || !std::isfinite(sort_bin))
    g.fail("sort_bin", "must be 0 or positive and finite (got " + value_text(sort_bin) + ")");
  return [=](Simulation& sim) {
    sim.restore_clock(static_cast<long>(step), time);
    sim.restore_timestep(automatic, safety, fixed);
    sim.set_sort(static_cast<long>(sort_every), sort_bin);
  };
}

// ---------------------------------------------------------------- /random

void write_random(const Simulation& sim, const RestartGroup& g) {
  const auto& state = sim.rng().state();
  g.write_unsigned("state", std::vector<std::uint64_t>(state.begin(), state.end()));
}

RestartInstall read_random(const RestartGroup& g) {
  const std::vector<std::uint64_t> words = g.read_unsigned("state", 4);
  std::array<std::uint64_t, 4> state{};
  std::copy(words.begin(), words.end(), state.begin());
  // xoshiro256** never leaves the all-zero state: it would draw 0 forever.
  if (std::all_of(state.begin(), state.end(), [](std::uint64_t w) { return w == 0; }))
    g.fail("state", "the generator state is all zero");
  return [state](Simulation& sim) { sim.rng().set_state(state); };
}

}  // namespace

std::vector<RestartSection> state_restart_sections() {
  return {
      {"particles", true, write_particles, read_particles, nullptr},
      {"contacts", true, write_contacts, read_contacts, nullptr},
      {"walls", true, write_walls, read_walls, nullptr},
      {"clock", true, write_clock, read_clock, nullptr},
      {"random", true, write_random, read_random, nullptr},
  };
}

}  // namespace polydem
