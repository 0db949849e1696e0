#pragma once
// The restart sections of the dynamic state: /particles, /contacts, /walls, /clock, /random
// (the model sections /model, /shapes, /materials are in restart_sections.cpp), and of the
// parts added through the extension API: /laboratory.
#include <vector>

#include "io/restart.hpp"

namespace polydem {

std::vector<RestartSection> state_restart_sections();

RestartSection laboratory_restart_section();    // restart_laboratory.cpp
RestartSection pore_network_restart_section();  // restart_pore_network.cpp

}  // namespace polydem
