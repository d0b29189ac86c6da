#pragma once
// Shared by the node files `weave_1.cpp`, `weave_3.cpp`, `weave_generator.cpp` (internal to the nodes area).

#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/library/patterns/pattern_resolution.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::weave_family {

using namespace nodes::pattern_resolution;

// --- weaves ------------------------------------------------------------------------------------------

// Height of horizontal (along u) and vertical threads of an T x T cell weave, with the thread across
// each cell given by `top_horizontal(i, j)`. gap: relative space between threads (B x 1 x 1 x 1 or
// double tensors), shape: 0 flat, 1 round.
struct Weave {
  at::Tensor height, opacity, mask_h, mask_v;
};

inline Weave weave(const at::Tensor& u, const at::Tensor& v, double tx, double ty, const at::Tensor& gap_x,
                   const at::Tensor& gap_y, const at::Tensor& shape, int period) {
  at::Tensor a = u * tx, b = v * ty;
  at::Tensor i = at::floor(a), j = at::floor(b);
  at::Tensor fa = a - i, fb = b - j;
  auto cross = [&](const at::Tensor& f, const at::Tensor& gap) {
    at::Tensor d = (2.0 * at::abs(f - 0.5)) / at::clamp(1.0 - gap, 1e-3, 1.0);
    at::Tensor r = at::clamp(1.0 - d * d, 0.0, 1.0);  // round (parabolic) profile
    at::Tensor flat = at::clamp(r * 4.0, 0.0, 1.0);
    return flat + shape * (r - flat);
  };
  at::Tensor ch = cross(fb, gap_y), cv = cross(fa, gap_x);  // horizontal threads vary across v
  // Which thread lies on top in each cell: plain weave for period 2, twill for period 4.
  at::Tensor k = ops::wrap(i + j, static_cast<double>(period));
  at::Tensor top_h = (k < period / 2.0).to(u.scalar_type());
  // Threads dip where they pass under the crossing one.
  at::Tensor bh = 0.7 + 0.3 * at::sin(M_PI * fa);
  at::Tensor bv = 0.7 + 0.3 * at::sin(M_PI * fb);
  at::Tensor hh = ch * bh, hv = cv * bv;
  at::Tensor h = top_h * at::maximum(hh, 0.6 * hv) + (1.0 - top_h) * at::maximum(hv, 0.6 * hh);
  at::Tensor oh = (ch > 0).to(u.scalar_type()), ov = (cv > 0).to(u.scalar_type());
  at::Tensor mh = oh * (top_h + (1.0 - top_h) * (1.0 - ov));
  at::Tensor mv = ov * ((1.0 - top_h) + top_h * (1.0 - oh));
  return {h, at::maximum(oh, ov), mh, mv};
}

inline NodeType make_weave(const char* name, const char* doc, int period) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "Weave height in [0,1].")};
  t.params = {def::integer("Tiling", 8, 1, 256, "Threads across the tile.")};
  t.kernel = [period](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const double T = static_cast<double>(c.i("Tiling"));
    at::Tensor g = at::full({1, 1, 1, 1}, 0.15, c.options()), s = at::full({1, 1, 1, 1}, 1.0, c.options());
    c.outputs = {full_res(c, weave(u, v, T, T, g, g, s, period).height)};
  };
  return t;
}

}  // namespace matgraph::nodes::weave_family
