#pragma once
// The detailed sky deck of `towers-dense` (towers_dense.cpp): the plain deck of `towers` with a
// coffered underside (transverse ribs, a spine and two edge beams), fascia fins on its sides, and on
// top a paneled floor (raised strips), parapets and rooftop equipment: air-handling units, water
// tanks, planters with trees and antenna masts. Everything stays inside the deck's box. Internal to
// src/scenario/builtin.

#include <vector>

#include "scenario/builtin/solids.h"

namespace si::builtin {

// Appends the deck (inspectable) and its detail. Trim (ribs, beams, fins, strips, parapets), trees
// and masts carry no interest points; the deck, units, tanks and planters do.
void AddSkyDeck(std::vector<Part>& parts);

}  // namespace si::builtin
