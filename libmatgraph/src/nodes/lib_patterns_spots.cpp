// Substance library noises and patterns, family "patterns_spots": bnw_spots_1/2/3, cells_1..4,
// gradient_linear_2/3.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

// --- bnw_spots_1/2/3 ----------------------------------------------------------------------------

// Lattice gradient angles: a seeded random angle per lattice point, turned by `turn` (B, 1) times a
// second seeded random angle, so the disorder moves the pattern continuously.
at::Tensor spot_angles(std::int64_t seed, std::int64_t cells, const at::Tensor& turn, const at::TensorOptions& o) {
  at::Tensor base = ops::uniform_tensor(seed, {1, cells * cells}, o) * (2.0 * M_PI);
  at::Tensor t = ops::uniform_tensor(seed ^ 0x2545F491, {1, cells * cells}, o) * (2.0 * M_PI);
  return base + turn.view({-1, 1}) * t;
}

struct SpotsPreset {
  const char* name;
  const char* doc;
  std::int64_t base_cells;  // coarsest octave's lattice cells per tile (times scale)
  int octaves;
  double roughness;  // amplitude ratio between octaves
  double contrast;   // gain around mid grey
};

NodeType make_spots(const SpotsPreset& p) {
  NodeType t;
  t.name = p.name;
  t.category = "generator";
  t.doc = p.doc;
  t.outputs = {def::output(OutputKindRule::Gray, "Black and white spots in [0,1], mean about 0.5.")};
  t.params = {def::integer("scale", 1, 1, 64, "Multiplies the number of spots across the tile."),
              def::real("Disorder", 0.0, 0.0, 100.0,
                        "Moves the pattern continuously (percent of a full random turn of every lattice gradient)."),
              def::real("disorder", 0.0, 0.0, 1.0, "The same as Disorder, in the older 0-1 units (the two add up)."),
              def::randomseed()};
  t.uses_seed = true;
  const SpotsPreset preset = p;
  t.kernel = [preset](NodeContext& c) {
    const auto o = c.options();
    at::Tensor turn = c.f("Disorder").view({-1, 1}) * 0.01 + c.f("disorder").view({-1, 1});
    at::Tensor sum;
    double l2 = 0.0;
    for (int k = 0; k < preset.octaves; ++k) {
      const std::int64_t cells = preset.base_cells * c.i("scale") * (std::int64_t{1} << k);
      const double amp = std::pow(preset.roughness, k);
      l2 += amp * amp;
      // Octaves finer than 4 pixels would alias: fade them out between 4 and 2 pixels.
      // The first octave is always drawn.
      const double band =
          k == 0 ? 1.0 : std::clamp((static_cast<double>(c.res) / static_cast<double>(cells) - 2.0) / 2.0, 0.0, 1.0);
      if (band <= 0.0) break;
      at::Tensor n =
          ops::perlin(c.res, cells, spot_angles(c.seed() + 7919 * (k + 1), cells, turn, o), o) * (amp * band);
      sum = sum.defined() ? sum + n : n;
    }
    at::Tensor n = sum / std::sqrt(l2);
    c.outputs = {at::clamp(n * preset.contrast + 0.5, 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

NodeType make_bnw_spots_1() {
  return make_spots({"bnw_spots_1",
                     "Large black and white spots: a fractal sum of gradient noise octaves, strongly contrasted. "
                     "Approximation: Substance's octave weights and contrast are matched by eye.",
                     2, 4, 0.55, 2.2});
}
NodeType make_bnw_spots_2() {
  return make_spots(
      {"bnw_spots_2",
       "Medium black and white spots with fine detail: a fractal sum of gradient noise octaves, contrasted. "
       "Approximation: Substance's octave weights and contrast are matched by eye.",
       4, 3, 0.6, 1.8});
}
NodeType make_bnw_spots_3() {
  return make_spots({"bnw_spots_3",
                     "Small, dense black and white spots: a fractal sum of fine gradient noise octaves, contrasted. "
                     "Approximation: Substance's octave weights and contrast are matched by eye.",
                     8, 2, 0.6, 1.6});
}

// --- cells_1..4 ----------------------------------------------------------------------------------

// Worley f1, f2 (cell units) of one jittered point per cell of an S x S grid; jitter: (B, 1).
std::pair<at::Tensor, at::Tensor> worley(std::int64_t S, std::int64_t R, std::int64_t seed, const at::Tensor& jitter,
                                         std::int64_t batch, const at::TensorOptions& o) {
  ops::Worley w = ops::worley(R, S, seed, jitter.expand({batch, 1}), o);
  return {w.f1, w.f2};
}

NodeType make_cells_1() {
  NodeType t;
  t.name = "cells_1";
  t.category = "generator";
  t.doc =
      "Cells: bright cell interiors falling to black at the borders between neighbouring cells (f2 - f1 Worley). "
      "Approximation: Substance's profile and Distance units are matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Cells in [0,1].")};
  t.params = {def::integer("scale", 8, 1, 128, "Cells across the tile."),
              def::real("Disorder", 100.0, 0.0, 100.0, "Jitter of the cell centres in percent: 0 is a regular grid."),
              def::integer("Distance", 10, 1, 100,
                           "Width of the ramp from the border to white, in hundredths of a cell (times 5)."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    auto [f1, f2] = worley(c.i("scale"), c.res, c.seed(), c.f("Disorder").view({-1, 1}) * 0.01, c.batch, c.options());
    const double w = 0.05 * static_cast<double>(c.i("Distance"));
    c.outputs = {at::clamp((f2 - f1) / w, 0.0, 1.0)};
  };
  return t;
}

NodeType make_cells_2() {
  NodeType t;
  t.name = "cells_2";
  t.category = "generator";
  t.doc =
      "Cell borders: white cells separated by black lines of `edge_width` (f2 - f1 Worley). "
      "Approximation: Substance's profile is matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Cells in [0,1].")};
  t.params = {def::integer("scale", 8, 1, 128, "Cells across the tile."),
              def::real("edge_width", 0.1, 0.0, 1.0, "Width of the dark border lines, in cells."), def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor one = at::ones({c.batch, 1}, c.options());
    auto [f1, f2] = worley(c.i("scale"), c.res, c.seed(), one, c.batch, c.options());
    at::Tensor w = at::clamp(c.f4("edge_width"), 1e-3, 1e9);
    c.outputs = {at::clamp((f2 - f1) / w, 0.0, 1.0)};
  };
  return t;
}

NodeType make_cells_3() {
  NodeType t;
  t.name = "cells_3";
  t.category = "generator";
  t.doc =
      "Soft round cells: 1 at each cell centre falling towards the borders (1 - f1 Worley), with adjustable hardness. "
      "Approximation: Substance's profile and Distance units are matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Cells in [0,1].")};
  t.params = {def::integer("scale", 8, 1, 128, "Cells across the tile."),
              def::real("Disorder", 100.0, 0.0, 100.0, "Jitter of the cell centres in percent."),
              def::real("disorder", 0.0, 0.0, 1.0, "The same as Disorder in the older 0-1 units (the two add up)."),
              def::integer("Distance", 10, 1, 100, "Radius of the bright cell centres, in tenths of a cell."),
              def::real("hardness", 0.0, 0.0, 1.0, "Sharpens the falloff towards a plateau with a hard edge."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor jit = c.f("Disorder").view({-1, 1}) * 0.01 + c.f("disorder").view({-1, 1});
    auto [f1, f2] = worley(c.i("scale"), c.res, c.seed(), jit, c.batch, c.options());
    const double radius = 0.1 * static_cast<double>(c.i("Distance"));
    at::Tensor h = c.f4("hardness");
    at::Tensor x = at::clamp(1.0 - f1 / radius, 0.0, 1.0);  // 1 at the centre, 0 at radius
    c.outputs = {at::clamp(x / (1.0 - 0.95 * h), 0.0, 1.0)};
  };
  return t;
}

NodeType make_cells_4() {
  NodeType t;
  t.name = "cells_4";
  t.category = "generator";
  t.doc =
      "Distance cells: 0 at each cell centre rising towards the borders (f1 Worley). "
      "Approximation: Substance's profile is matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Cells in [0,1].")};
  t.params = {def::integer("scale", 8, 1, 128, "Cells across the tile."),
              def::real("disorder", 1.0, 0.0, 1.0, "Jitter of the cell centres: 0 is a regular grid."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    auto [f1, f2] = worley(c.i("scale"), c.res, c.seed(), c.f("disorder").view({-1, 1}), c.batch, c.options());
    c.outputs = {at::clamp(f1 * 1.25, 0.0, 1.0)};
  };
  return t;
}

// --- gradient_linear_2/3 -------------------------------------------------------------------------

// The coordinate across the ramp for quarter turns `rot` (like gradient_linear_1), times `n` tilings,
// reduced to [0,1) within each period.
at::Tensor ramp_coord(std::int64_t res, std::int64_t rot, std::int64_t n, const at::TensorOptions& o) {
  auto [u, v] = ops::uv_grid(res, o);
  at::Tensor x;
  switch (rot) {
    case 1: x = v; break;
    case 2: x = 1.0 - u; break;
    case 3: x = 1.0 - v; break;
    default: x = u; break;
  }
  at::Tensor p = x * static_cast<double>(n);
  return p - at::floor(p);
}

NodeType make_gradient_linear_2() {
  NodeType t;
  t.name = "gradient_linear_2";
  t.category = "generator";
  t.doc = "A symmetric ramp, black at the edges and white in the middle, repeated `Tiling` times across the tile.";
  t.outputs = {def::output(OutputKindRule::Gray, "The ramp.")};
  t.params = {def::integer("Tiling", 1, 1, 64, "Number of ramps across the tile."),
              def::integer("rotation", 0, 0, 3, "Quarter turns: 0 ramps along u, 1 along v (2 and 3 mirror them).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = ramp_coord(c.res, c.i("rotation"), c.i("Tiling"), c.options());
    c.outputs = {at::clamp(1.0 - at::abs(2.0 * x - 1.0), 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

NodeType make_gradient_linear_3() {
  NodeType t;
  t.name = "gradient_linear_3";
  t.category = "generator";
  t.doc =
      "A ramp from black up to white at `position` and back down to black, repeated `Tiling` times across the tile.";
  t.outputs = {def::output(OutputKindRule::Gray, "The ramp.")};
  t.params = {def::integer("Tiling", 1, 1, 64, "Number of ramps across the tile."),
              def::real("position", 0.5, 0.0, 1.0, "Where the white peak lies within each ramp."),
              def::integer("rotation", 0, 0, 3,
                           "Quarter turns: 0 ramps left to right, 1 top to bottom, 2 right to left, 3 bottom to top.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = ramp_coord(c.res, c.i("rotation"), c.i("Tiling"), c.options());
    at::Tensor p = c.f4("position");
    at::Tensor up = x / at::clamp(p, 1e-4, 1.0), down = (1.0 - x) / at::clamp(1.0 - p, 1e-4, 1.0);
    c.outputs = {at::clamp(at::where(x < p, up, down), 0.0, 1.0)};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(lib_patterns_spots) {
  registry.add(make_bnw_spots_1());
  registry.add(make_bnw_spots_2());
  registry.add(make_bnw_spots_3());
  registry.add(make_cells_1());
  registry.add(make_cells_2());
  registry.add(make_cells_3());
  registry.add(make_cells_4());
  registry.add(make_gradient_linear_2());
  registry.add(make_gradient_linear_3());
}

}  // namespace matgraph
