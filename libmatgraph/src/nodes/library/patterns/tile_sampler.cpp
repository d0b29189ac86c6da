// `tile_sampler`: Substance library, patterns.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::tile_sampler {

// --- tile_sampler ---------------------------------------------------------------------------------------

// Profile of the tile_sampler patterns at shape coordinates (x, y), 1 at the shape's edge.
at::Tensor pattern_profile(std::int64_t pattern, const at::Tensor& x, const at::Tensor& y, const at::Tensor& aa) {
  at::Tensor r2 = x * x + y * y;
  at::Tensor r = at::sqrt(r2 + 1e-12);
  at::Tensor m = at::maximum(at::abs(x), at::abs(y));
  switch (pattern) {
    case 1: return at::clamp((1.0 - m) / aa + 0.5, 0.0, 1.0);                                                  // square
    case 2: return at::clamp((1.0 - r) / aa + 0.5, 0.0, 1.0);                                                  // disc
    case 4: return at::where(r < 1.0, 0.5 + 0.5 * at::cos(M_PI * at::clamp(r, 0.0, 1.0)), at::zeros_like(r));  // bell
    case 5: return at::clamp(at::exp(-4.0 * r2) - std::exp(-4.0), 0.0, 1.0) / (1.0 - std::exp(-4.0));  // gaussian
    case 6: {
      at::Tensor q = at::clamp(1.0 - r, 0.0, 1.0);
      return q * q * q;
    }                                                                       // thorn
    case 7: return at::clamp(1.0 - m, 0.0, 1.0);                            // pyramid
    case 15: return at::clamp(1.0 - r, 0.0, 1.0);                           // cone
    case 16: return at::sqrt(at::clamp(1.0 - r2, 0.0, 1.0) + 1e-6) - 1e-3;  // hemisphere
    default: return at::clamp(1.0 - r2, 0.0, 1.0);                          // paraboloid
  }
}

NodeType make_tile_sampler() {
  NodeType t;
  t.name = "tile_sampler";
  t.category = "generator";
  t.doc =
      "Tile sampler: a grid of shapes with random scale, position and brightness per tile (maximum where they "
      "overlap). "
      "Approximation: only the built-in shapes, no map inputs; unlisted patterns are drawn as paraboloids.";
  t.outputs = {def::output(OutputKindRule::Gray, "Tiles in [0,1].")};
  t.params = {def::integer("x_amount", 4, 1, 64, "Tiles across."),
              def::integer("y_amount", 4, 1, 64, "Tiles down."),
              def::integer("pattern", 3, 0, 32,
                           "Shape: 1 square, 2 disc, 3 paraboloid, 4 bell, 5 gaussian, 6 thorn, 7 pyramid, 15 cone, 16 "
                           "hemisphere; others paraboloid."),
              def::real("scale", 1.0, 0.0, 10.0, "Size of the shapes (1: a shape fills its tile)."),
              def::real("scale_random", 0.0, 0.0, 1.0, "Random shrinking of each shape."),
              def::real("position_random", 0.0, 0.0, 10.0, "Random displacement of each shape, in tiles."),
              def::real("color_random", 0.0, 0.0, 1.0, "Random darkening of each shape."),
              def::real("color_parametrization_multiplier", 1.0, 0.0, 10.0, "Multiplies the brightness of the shapes."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    const std::int64_t X = c.i("x_amount"), Y = c.i("y_amount"), pat = c.i("pattern"), sd = c.seed();
    auto [u, v] = ops::uv_grid(c.res, o);
    const double fx = static_cast<double>(X), fy = static_cast<double>(Y);
    at::Tensor a = u * fx, b = v * fy;
    at::Tensor ci = at::floor(a), cj = at::floor(b);
    at::Tensor r1 = ops::uniform_tensor(sd + 41, {X * Y}, o) - 0.5, r2 = ops::uniform_tensor(sd + 42, {X * Y}, o) - 0.5;
    at::Tensor r3 = ops::uniform_tensor(sd + 43, {X * Y}, o), r4 = ops::uniform_tensor(sd + 44, {X * Y}, o);
    at::Tensor sc = c.f4("scale") * 0.5, srnd = c.f4("scale_random"), prnd = c.f4("position_random");
    at::Tensor crnd = c.f4("color_random"), mult = c.f4("color_parametrization_multiplier");
    const double aa = 2.0 * static_cast<double>(std::max(X, Y)) / 256.0;  // edge softness: about a pixel at 256 px
    // Shapes displaced by up to one tile can reach a pixel from the neighbouring tiles.
    const int reach = 1;
    at::Tensor out;
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        at::Tensor ni = ci + di, nj = cj + dj;
        at::Tensor idx = (ops::wrap(nj, fy) * fx + ops::wrap(ni, fx)).to(at::kLong).reshape({-1});
        auto pick = [&](const at::Tensor& r) { return r.index_select(0, idx).view({1, 1, c.res, c.res}); };
        at::Tensor px = ni + 0.5 + prnd * pick(r1), py = nj + 0.5 + prnd * pick(r2);
        at::Tensor s = at::clamp(sc * (1.0 - srnd * pick(r3)), 1e-4, 1e9);
        at::Tensor shape = pattern_profile(pat, (a - px) / s, (b - py) / s, aa / s.detach().clamp_min(0.05));
        at::Tensor lum = at::clamp(mult * (1.0 - crnd * pick(r4)), 0.0, 1.0);
        at::Tensor val = shape * lum;
        out = out.defined() ? at::maximum(out, val) : val;
      }
    c.outputs = {at::clamp(out, 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

}  // namespace matgraph::nodes::tile_sampler

namespace matgraph {

MATGRAPH_REGISTER_NODES(tile_sampler) {
  registry.add(def::with_test_params(nodes::tile_sampler::make_tile_sampler(),
                                     {{"color_parametrization_multiplier", ParamValue::real(0.8)},
                                      {"color_random", ParamValue::real(0.5)},
                                      {"position_random", ParamValue::real(0.2)},
                                      {"scale_random", ParamValue::real(0.3)}}));
}

}  // namespace matgraph
