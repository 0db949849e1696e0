// contact linear [normal depth|area] [damping none|local A|viscous Z [tangential ZT]]
//                [frame relative|absolute]
#include "physics/contact_law.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {
void contact_command(Context& ctx, const Args& args) {
  require_args(args, 1,
               "contact linear [normal depth|area] "
               "[damping none|local A|viscous Z [tangential ZT]] "
               "[frame relative|absolute]");
  if (args[0] != "linear")
    throw Error("contact law '" + args[0] + "' is unknown (available: linear)");
  const Keywords kw(args, 1, {{"normal", 1}, {"damping", kVariadic}, {"frame", 1}});
  ContactSettings settings;
  const std::string normal = kw.word("normal", "depth");
  if (normal == "depth")
    settings.normal = NormalLaw::Depth;
  else if (normal == "area")
    settings.normal = NormalLaw::Area;
  else
    throw Error("normal must be 'depth' or 'area', got '" + normal + "'");
  if (kw.has("damping")) {
    const auto& d = kw.values("damping");
    if (d[0] == "none" && d.size() == 1) {
      settings.damping = Damping::None;
    } else if (d[0] == "local" && d.size() == 2) {
      settings.damping = Damping::Local;
      settings.local_alpha = parse_number(d[1], "local damping");
      if (!(settings.local_alpha >= 0.0 && settings.local_alpha < 1.0))
        throw Error("local damping must be in [0, 1)");
    } else if (d[0] == "viscous" && (d.size() == 2 || (d.size() == 4 && d[2] == "tangential"))) {
      settings.damping = Damping::Viscous;
      settings.viscous_zeta = parse_number(d[1], "viscous damping ratio");
      if (!(settings.viscous_zeta >= 0.0 && settings.viscous_zeta < 1.0))
        throw Error("viscous damping ratio must be in [0, 1)");
      if (d.size() == 4) {
        settings.tangential_zeta = parse_number(d[3], "tangential damping ratio");
        if (!(settings.tangential_zeta >= 0.0 && settings.tangential_zeta < 1.0))
          throw Error("tangential damping ratio must be in [0, 1)");
      }
    } else {
      throw Error("damping must be 'none', 'local A' or 'viscous Z [tangential ZT]'");
    }
  }
  const std::string frame = kw.word("frame", "relative");
  if (frame == "relative")
    settings.frame = DampingFrame::Relative;
  else if (frame == "absolute")
    settings.frame = DampingFrame::Absolute;
  else
    throw Error("frame must be 'relative' or 'absolute', got '" + frame + "'");
  settings.friction_override = ctx.sim.contact().friction_override;
  ctx.sim.set_contact(settings);
}
}  // namespace

void register_command_contact(Registry& registry) {
  registry.add({"contact", "choose the contact law and damping", contact_command});
}

}  // namespace polydem::script
