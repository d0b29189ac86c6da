// Substance library grunge maps, family "patterns_spots": grunge_map_001 .. grunge_map_015, one
// shared implementation with a preset per map.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::grunge_maps {

// A fractal sum of Perlin octaves from `cells` lattice cells per tile (B x 1 x R x R); the first
// octave is always drawn, finer ones fade out below 4 pixels per cell.
at::Tensor grunge_fractal(std::int64_t res, std::int64_t seed, std::int64_t cells, int octaves, double rough,
                          const at::TensorOptions& o) {
  at::Tensor sum;
  for (int k = 0; k < octaves; ++k) {
    const std::int64_t n = cells << k;
    const double band =
        k == 0 ? 1.0 : std::clamp((static_cast<double>(res) / static_cast<double>(n) - 2.0) / 2.0, 0.0, 1.0);
    if (band <= 0.0) break;
    at::Tensor a = ops::uniform_tensor(seed + 15485863 * (k + 1), {1, n * n}, o) * (2.0 * M_PI);
    at::Tensor p = ops::perlin(res, n, a, o) * (std::pow(rough, k) * band);
    sum = sum.defined() ? sum + p : p;
  }
  return sum;
}

// Zero mean, unit standard deviation per image.
at::Tensor grunge_standardise(const at::Tensor& x) {
  at::Tensor m = x.mean({1, 2, 3}, true);
  return (x - m) / at::sqrt((x - m).pow(2).mean({1, 2, 3}, true) + 1e-12);
}

// Worley f2 - f1 (cell units) of an S x S jittered grid: 0 on the borders between cells. 1 x 1 x R x R.
at::Tensor grunge_borders(std::int64_t res, std::int64_t seed, std::int64_t S, const at::TensorOptions& o) {
  const double fs = static_cast<double>(S);
  at::Tensor jx = ops::uniform_tensor(seed, {1, S * S}, o) - 0.5,
             jy = ops::uniform_tensor(seed + 1, {1, S * S}, o) - 0.5;
  auto [u, v] = ops::uv_grid(res, o);
  at::Tensor x = (u * fs).reshape({1, res * res}), y = (v * fs).reshape({1, res * res});
  at::Tensor cx = at::floor(x), cy = at::floor(y);
  at::Tensor f1 = at::full({1, res * res}, 1e9, o), f2 = f1.clone();
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      at::Tensor nx = cx + dx, ny = cy + dy;
      at::Tensor idx = (ops::wrap(ny, fs) * fs + ops::wrap(nx, fs)).to(at::kLong).reshape({res * res});
      at::Tensor ox = x - (nx + 0.5 + ops::pick(jx, idx)), oy = y - (ny + 0.5 + ops::pick(jy, idx));
      at::Tensor d = at::sqrt(ox * ox + oy * oy + 1e-12);
      at::Tensor closer = d < f1;
      f2 = at::where(closer, f1, at::minimum(f2, d));
      f1 = at::where(closer, d, f1);
    }
  return (f2 - f1).view({1, 1, res, res});
}

enum class Style { Fractal, Ridged, Spots, Streaks, Cellular };

struct GrungePreset {
  int number;
  const char* look;
  Style style;
  std::int64_t cells;
  int octaves;
  double rough;
  double cracks;  // default crack amount
};

NodeType make_grunge(const GrungePreset& p) {
  char name[32];
  std::snprintf(name, sizeof name, "grunge_map_%03d", p.number);
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc =
      std::string("Grunge map ") + std::to_string(p.number) + ": " + p.look +
      ", with balance, contrast and invert. Approximation: a procedural look-alike, not Substance's bitmap-based map.";
  t.outputs = {def::output(OutputKindRule::Gray, "The grunge in [0,1].")};
  t.params = {
      def::real("balance", 0.5, 0.0, 1.0, "Shifts the grey levels: higher is brighter."),
      def::real("contrast", 0.0, 0.0, 1.0, "Steepens the grey levels around mid grey (1: nearly black and white)."),
      def::boolean("invert", false, "Inverts the result."),
      def::real("cracks", p.cracks, 0.0, 1.0, "Darkens thin crack lines along the borders of random cells."),
      def::boolean(
          "non_square_expansion", false,
          "Substance's compensation for non-square outputs; matgraph outputs are square, so it has no effect."),
      def::randomseed()};
  t.uses_seed = true;
  const GrungePreset g = p;
  t.kernel = [g](NodeContext& c) {
    const auto o = c.options();
    const std::int64_t R = c.res, seed = c.seed() + 1000003 * g.number;
    at::Tensor n = grunge_fractal(R, seed, g.cells, g.octaves, g.rough, o);
    switch (g.style) {
      case Style::Ridged: n = -at::abs(n); break;
      case Style::Spots: n = at::pow(at::clamp(grunge_standardise(n) + 0.5, 0.0, 1e9), 2.0); break;
      case Style::Streaks: {
        at::Tensor len = at::full({1, 1, 1, 1}, 0.4, o), ang = at::zeros({1, 1, 1, 1}, o);
        n = ops::line_blur(n, len, ang);
        break;
      }
      case Style::Cellular:
        n = grunge_standardise(grunge_borders(R, seed + 7, g.cells * 2, o)) + 0.6 * grunge_standardise(n);
        break;
      default: break;
    }
    at::Tensor x = grunge_standardise(n) * 0.18 + 0.5;  // about [0,1], mean 0.5
    at::Tensor cr = c.f4("cracks");
    at::Tensor lines = 1.0 - at::clamp(grunge_borders(R, seed + 11, 6, o) / 0.06, 0.0, 1.0);  // 1 on the cracks
    x = x * (1.0 - cr * lines);
    x = x + (c.f4("balance") - 0.5);
    x = (x - 0.5) / (1.0 - 0.95 * c.f4("contrast")) + 0.5;
    if (c.i("invert") != 0) x = 1.0 - x;
    c.outputs = {at::clamp(x, 0.0, 1.0).expand({c.batch, 1, R, R}).contiguous()};
  };
  return t;
}

const GrungePreset kGrunge[] = {
    {1, "soft cloudy stains", Style::Fractal, 2, 4, 0.6, 0.0},
    {2, "ridged, vein-like grime", Style::Ridged, 4, 3, 0.6, 0.0},
    {3, "scattered blotches", Style::Spots, 4, 3, 0.55, 0.0},
    {4, "horizontal smears", Style::Streaks, 4, 2, 0.5, 0.0},
    {5, "cellular, stony grime", Style::Cellular, 4, 2, 0.5, 0.0},
    {6, "fine ridged grime", Style::Ridged, 8, 2, 0.6, 0.0},
    {7, "fine mottled grime", Style::Fractal, 8, 2, 0.7, 0.0},
    {8, "dense smeared grime", Style::Streaks, 8, 1, 0.5, 0.0},
    {9, "fine scattered specks", Style::Spots, 8, 2, 0.6, 0.0},
    {10, "cracked crust", Style::Fractal, 4, 3, 0.55, 0.5},
    {11, "large stains with cracks", Style::Fractal, 2, 4, 0.5, 0.3},
    {12, "large ridged stains", Style::Ridged, 2, 4, 0.55, 0.0},
    {13, "cellular stains", Style::Cellular, 2, 3, 0.6, 0.0},
    {14, "large blotches", Style::Spots, 2, 4, 0.5, 0.0},
    {15, "soft smears", Style::Streaks, 4, 2, 0.6, 0.0},
};

}  // namespace matgraph::nodes::grunge_maps

namespace matgraph {

MATGRAPH_REGISTER_NODES(grunge_maps) {
  using namespace nodes::grunge_maps;
  for (const auto& p : kGrunge)
    registry.add(def::with_test_params(
        make_grunge(p),
        {{"balance", ParamValue::real(0.45)}, {"contrast", ParamValue::real(0.3)}, {"cracks", ParamValue::real(0.4)}}));
}

}  // namespace matgraph
