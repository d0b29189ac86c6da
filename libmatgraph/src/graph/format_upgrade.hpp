#pragma once
// Reading graphs written by older format versions (internal to the graph area).

#include "matgraph/graph.hpp"

namespace matgraph {

/// Rewrites the parameters of a graph read from format version 1 so that it looks as it did
/// under version 1's node semantics (docs/graph-format.md, "Version history"): version 2 follows
/// Substance's conventions for `uniform`'s default colour, `transformation`'s matrix order and
/// offset, the `levels` midtone curve and `safe_transform`'s rotation, offset and even-tile shift.
void upgrade_from_version_1(Graph& g);

}  // namespace matgraph

namespace matgraph {

/// Rewrites the parameters of a graph read from format version 2 for version 3's node semantics:
/// `edge_detect` (Substance's construction: black edges on white, default roundness 4) and
/// `make_it_tile_photo_grayscale` (default band width 0.1). `warp`'s half-pixel change of slope
/// (backward differences) has no parameter to convert.
void upgrade_from_version_2(Graph& g);

}  // namespace matgraph
