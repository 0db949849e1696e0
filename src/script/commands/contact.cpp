// contact linear [normal depth|area|energy] [damping none|local A|viscous Z [tangential ZT]]
//                [dashpot nominal|contact] [coulomb total|elastic] [frame relative|absolute]
#include <string>
#include <vector>

#include "physics/contact_law.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

// The words after `damping`: none; local A; viscous Z [tangential ZT].
bool damping_words_fit(const std::vector<std::string>& d, Damping damping) {
  switch (damping) {
    case Damping::None:
      return d.size() == 1;
    case Damping::Local:
      return d.size() == 2;
    case Damping::Viscous:
      return d.size() == 2 || (d.size() == 4 && d[2] == "tangential");
  }
  return false;
}

void contact_command(Context& ctx, const Args& args) {
  require_args(args, 1,
               "contact linear [normal depth|area|energy] "
               "[damping none|local A|viscous Z [tangential ZT]] "
               "[dashpot nominal|contact] [coulomb total|elastic] [frame relative|absolute]");
  if (args[0] != "linear")
    throw Error("contact law '" + args[0] + "' is unknown (available: linear)");
  const Keywords kw(
      args, 1,
      {{"normal", 1}, {"damping", kVariadic}, {"dashpot", 1}, {"coulomb", 1}, {"frame", 1}});
  // The names and the ranges are the settings' own (physics/contact_law.hpp,
  // check_contact_settings through set_contact), as restarts read them.
  ContactSettings settings;
  const std::string normal = kw.word("normal", "depth");
  if (!normal_law_from_name(normal, settings.normal))
    throw Error("normal must be 'depth', 'area' or 'energy', got '" + normal + "'");
  if (kw.has("damping")) {
    const auto& d = kw.values("damping");
    if (!damping_from_name(d[0], settings.damping) || !damping_words_fit(d, settings.damping))
      throw Error("damping must be 'none', 'local A' or 'viscous Z [tangential ZT]'");
    if (settings.damping == Damping::Local)
      settings.local_alpha = parse_number(d[1], "local damping");
    if (settings.damping == Damping::Viscous) {
      settings.viscous_zeta = parse_number(d[1], "viscous damping ratio");
      if (d.size() == 4) settings.tangential_zeta = parse_number(d[3], "tangential damping ratio");
      // The settings' "same as the normal one" (kSameAsNormal) is not a ratio a deck may give.
      if (settings.tangential_zeta == ContactSettings::kSameAsNormal && d.size() == 4)
        throw Error("tangential damping ratio must be in [0, 1) (got " + d[3] + ")");
    }
  }
  const std::string dashpot = kw.word("dashpot", "nominal");
  if (!dashpot_stiffness_from_name(dashpot, settings.dashpot))
    throw Error("dashpot must be 'nominal' or 'contact', got '" + dashpot + "'");
  const std::string coulomb = kw.word("coulomb", "total");
  if (!coulomb_cap_from_name(coulomb, settings.coulomb))
    throw Error("coulomb must be 'total' or 'elastic', got '" + coulomb + "'");
  const std::string frame = kw.word("frame", "relative");
  if (!damping_frame_from_name(frame, settings.frame))
    throw Error("frame must be 'relative' or 'absolute', got '" + frame + "'");
  settings.friction_override = ctx.sim.contact().friction_override;
  ctx.sim.set_contact(settings);
}
}  // namespace

void register_command_contact(Registry& registry) {
  registry.add({"contact", "choose the contact law and damping", contact_command});
}

}  // namespace polydem::script
