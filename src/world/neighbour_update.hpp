// Keeps the pair lists valid: rebuilds them when some grain has moved more than half the
// skin since the last build (or a wall has moved enough to matter), and carries every
// contact's history over to the new list by merging the two sorted key lists.
#pragma once
#include "world/world.hpp"

namespace dem2d {

// d2max: the largest squared displacement of a grain since the last rebuild (the step
// measures it while it packs the grains); walls are checked here.
bool needs_rebuild(const World& w, double d2max);
void rebuild_pairs(World& w);
// The gather index and the per-pair parameter index of the current pair list.
void index_pairs(World& w);
// wall_offset of the current (grain-sorted) grain-wall list, so the per-grain gather adds
// a grain's wall contacts itself.
void index_walls(World& w);

}  // namespace dem2d
