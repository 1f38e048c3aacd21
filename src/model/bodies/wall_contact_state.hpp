// The wall's contact state from its touching points (contract::WallContactState): which of its
// vertices touch a fixed boundary, and whether any touching point slides.
#pragma once

#include "contract/run_folder.hpp"
#include "model/bodies/outline_contact.hpp"
#include "model/bodies/wall_soil_interaction.hpp"

namespace sphwall {

// Vertex order of the wall's polygon (wall_geometry.hpp): heel, toe, front top, back top.
contract::WallContactState classify_contact(const OutlineContactResult& contact);

// The state of a base standing on a soil foundation, from the soil's load on it: no contact
// while nothing presses it; the heel (toe) lifted when its quarter of the base carries under
// 1 % of the base's normal load; sliding when particles carrying more than half of it have
// their shear at the interface's bound; sticking otherwise.
contract::WallContactState classify_soil_base(const BaseLoad& base);

}  // namespace sphwall
