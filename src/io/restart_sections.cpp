// The sections of a restart file (layout in manual/formats.md). Every value that the step loop
// reads is stored as the exact double: the derived values of shapes and particles (area, polar
// moment, mass, inertia) too, instead of being recomputed, so that a continued run is
// bit-identical to an uninterrupted one.
#include <algorithm>
#include <cmath>
#include <utility>

#include "io/restart.hpp"
#include "io/restart_checks.hpp"
#include "io/restart_state_sections.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"

namespace polydem {

namespace {

// ---------------------------------------------------------------- /model

void write_model(const Simulation& sim, const RestartGroup& g) {
  g.set_double("thickness", sim.thickness());
  g.set_doubles("gravity", {sim.gravity().x, sim.gravity().y});
  g.set_string("normal_law", normal_law_name(sim.contact().normal));
  g.set_string("damping", damping_name(sim.contact().damping));
  g.set_double("local_alpha", sim.contact().local_alpha);
  g.set_double("viscous_zeta", sim.contact().viscous_zeta);
  g.set_double("tangential_zeta", sim.contact().tangential_ratio());
  g.set_string("damping_frame", damping_frame_name(sim.contact().frame));
  g.set_string("dashpot_stiffness", dashpot_stiffness_name(sim.contact().dashpot));
  g.set_string("coulomb_cap", coulomb_cap_name(sim.contact().coulomb));
  g.set_double("friction_override", sim.contact().friction_override);
  g.set_double("neighbor_skin", sim.neighbor_skin());
  g.set_double("max_depth_ratio_allowed", sim.max_depth_ratio_allowed());
}

RestartInstall read_model(const RestartGroup& g) {
  const double thickness = g.get_double("thickness");
  refuse(g, check_thickness(thickness));
  const std::vector<double> gravity = g.get_doubles("gravity", 2);
  refuse(g, check_gravity({gravity[0], gravity[1]}));
  ContactSettings contact;
  const std::string law = g.get_string("normal_law");
  if (!normal_law_from_name(law, contact.normal))
    g.fail("normal_law", "unknown normal law '" + law + "'");
  const std::string damping = g.get_string("damping");
  if (!damping_from_name(damping, contact.damping))
    g.fail("damping", "unknown damping '" + damping + "'");
  contact.local_alpha = g.get_double("local_alpha");
  contact.viscous_zeta = g.get_double("viscous_zeta");
  // Files written before the tangential dashpot existed had none.
  contact.tangential_zeta =
      g.has_attribute("tangential_zeta") ? g.get_double("tangential_zeta") : 0.0;
  // Files written before the frame existed damped absolute velocities.
  const std::string frame =
      g.has_attribute("damping_frame") ? g.get_string("damping_frame") : "absolute";
  if (!damping_frame_from_name(frame, contact.frame))
    g.fail("damping_frame", "unknown damping frame '" + frame + "'");
  // Files written before these choices existed had the nominal dashpot and the total cap.
  const std::string dashpot =
      g.has_attribute("dashpot_stiffness") ? g.get_string("dashpot_stiffness") : "nominal";
  if (!dashpot_stiffness_from_name(dashpot, contact.dashpot))
    g.fail("dashpot_stiffness", "unknown dashpot stiffness '" + dashpot + "'");
  const std::string coulomb =
      g.has_attribute("coulomb_cap") ? g.get_string("coulomb_cap") : "total";
  if (!coulomb_cap_from_name(coulomb, contact.coulomb))
    g.fail("coulomb_cap", "unknown Coulomb cap '" + coulomb + "'");
  contact.friction_override = g.get_double("friction_override");
  refuse(g, check_contact_settings(contact));
  const double skin = g.get_double("neighbor_skin");
  check_skin(g, skin);
  const double max_depth_ratio = g.get_double("max_depth_ratio_allowed");
  // A fraction of the bounding radius (0.5 in every run): above 1 the guard on overlaps deeper
  // than a grain's half-size would be off.
  if (!(max_depth_ratio > 0.0 && max_depth_ratio <= 1.0))
    g.fail("max_depth_ratio_allowed",
           "must be in (0, 1] (got " + value_text(max_depth_ratio) + ")");
  return [=](Simulation& sim) {
    sim.restore_model(thickness, contact);
    sim.set_gravity({gravity[0], gravity[1]});
    sim.set_neighbor_skin(skin);
    sim.set_max_depth_ratio_allowed(max_depth_ratio);
  };
}

// ---------------------------------------------------------------- /shapes

void write_shapes(const Simulation& sim, const RestartGroup& g) {
  std::vector<std::string> names;
  std::vector<std::int64_t> counts;
  std::vector<double> vertices, area, polar_moment, radius, min_width;
  for (const Shape& s : sim.shapes()) {
    names.push_back(s.name);
    counts.push_back(static_cast<std::int64_t>(s.vertices.size()));
    for (const Vec2& v : s.vertices) {
      vertices.push_back(v.x);
      vertices.push_back(v.y);
    }
    area.push_back(s.area);
    polar_moment.push_back(s.polar_moment);
    radius.push_back(s.radius);
    min_width.push_back(s.min_width);
  }
  g.write_strings("name", names);
  g.write_integers("vertex_count", counts);
  g.write_doubles("vertices", vertices, 2, "m");
  g.write_doubles("area", area, 1, "m^2");
  g.write_doubles("polar_moment", polar_moment, 1, "m^4");
  g.write_doubles("radius", radius, 1, "m");
  g.write_doubles("min_width", min_width, 1, "m");
}

RestartInstall read_shapes(const RestartGroup& g) {
  const std::vector<std::string> names = g.read_strings("name");
  const std::size_t n = names.size();
  const std::vector<std::int64_t> counts = g.read_integers("vertex_count", 1, n);
  std::size_t total = 0;
  for (std::int64_t c : counts) {
    if (c < kMinVertices || c > kMaxVertices)
      g.fail("vertex_count", "a shape has " + std::to_string(c) + " vertices");
    total += static_cast<std::size_t>(c);
  }
  const std::vector<double> vertices = g.read_doubles("vertices", 2, total);
  require_finite(g, "vertices", vertices);
  const std::vector<double> area = g.read_doubles("area", 1, n);
  const std::vector<double> polar_moment = g.read_doubles("polar_moment", 1, n);
  const std::vector<double> radius = g.read_doubles("radius", 1, n);
  const std::vector<double> min_width = g.read_doubles("min_width", 1, n);
  require_unique_names(g, names, "shape");
  std::vector<Shape> shapes(n);
  std::size_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Shape& s = shapes[k];
    s.name = names[k];
    for (std::int64_t v = 0; v < counts[k]; ++v, ++next)
      s.vertices.push_back({vertices[2 * next], vertices[2 * next + 1]});
    s.area = area[k];
    s.polar_moment = polar_moment[k];
    s.radius = radius[k];
    s.min_width = min_width[k];
    check_stored_shape(g, s);
  }
  return [shapes = std::move(shapes)](Simulation& sim) { sim.restore_shapes(shapes); };
}

// ---------------------------------------------------------------- /materials

void write_materials(const Simulation& sim, const RestartGroup& g) {
  std::vector<std::string> names;
  std::vector<double> density, kn, ks, friction;
  for (const Material& m : sim.materials()) {
    names.push_back(m.name);
    density.push_back(m.density);
    kn.push_back(m.kn);
    ks.push_back(m.ks);
    friction.push_back(m.friction);
  }
  g.write_strings("name", names);
  g.write_doubles("density", density, 1, "kg/m^3");
  // The unit of kn follows the normal law of /model.
  g.write_doubles("kn", kn, 1, sim.contact().normal == NormalLaw::Area ? "N/m^2" : "N/m");
  g.write_doubles("ks", ks, 1, "N/m");
  g.write_doubles("friction", friction, 1, "");
}

RestartInstall read_materials(const RestartGroup& g) {
  const std::vector<std::string> names = g.read_strings("name");
  const std::size_t n = names.size();
  const std::vector<double> density = g.read_doubles("density", 1, n);
  const std::vector<double> kn = g.read_doubles("kn", 1, n);
  const std::vector<double> ks = g.read_doubles("ks", 1, n);
  const std::vector<double> friction = g.read_doubles("friction", 1, n);
  require_unique_names(g, names, "material");
  std::vector<Material> materials;
  for (std::size_t k = 0; k < n; ++k) {
    materials.push_back({names[k], density[k], kn[k], ks[k], friction[k]});
    refuse(g, check_material(materials.back()));
  }
  return [materials = std::move(materials)](Simulation& sim) { sim.restore_materials(materials); };
}

}  // namespace

std::vector<RestartSection> restart_sections() {
  // Order matters for installing: particles need their shapes and materials.
  std::vector<RestartSection> sections = {
      {"model", true, write_model, read_model, nullptr},
      {"shapes", true, write_shapes, read_shapes, nullptr},
      {"materials", true, write_materials, read_materials, nullptr},
  };
  for (RestartSection& s : state_restart_sections()) sections.push_back(std::move(s));
  // Parts added later append their section here, optional (required = false) so that files
  // of version 1 without them still read. The pore network refers to particles by id and
  // reads the laboratory's drains: after both.
  sections.push_back(laboratory_restart_section());
  sections.push_back(pore_network_restart_section());
  return sections;
}

}  // namespace polydem
