#pragma once
// Shared by the node files `gaussian_spots_1.cpp`, `gaussian_spots_2.cpp` (internal to the nodes area).

#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::gaussian_spots_family {

// --- gaussian_spots_1/2 --------------------------------------------------------------------------

inline NodeType make_gauss_spots(const char* name, const char* doc, std::int64_t cells, double sigma_lo,
                                 double sigma_hi) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "White Gaussian spots on black, in [0,1].")};
  t.params = {def::randomseed()};
  t.uses_seed = true;
  t.kernel = [cells, sigma_lo, sigma_hi](NodeContext& c) {
    const std::int64_t R = c.res, S = cells;
    const auto o = c.options();
    const double fs = static_cast<double>(S);
    at::Tensor jx = ops::uniform_tensor(c.seed(), {1, S * S}, o) - 0.5,
               jy = ops::uniform_tensor(c.seed() + 1, {1, S * S}, o) - 0.5;
    at::Tensor sg = ops::uniform_tensor(c.seed() + 2, {1, S * S}, o) * (sigma_hi - sigma_lo) + sigma_lo;
    at::Tensor amp = ops::uniform_tensor(c.seed() + 3, {1, S * S}, o) * 0.6 + 0.4;
    auto [u, v] = ops::uv_grid(R, o);
    at::Tensor x = (u * fs).reshape({1, R * R}), y = (v * fs).reshape({1, R * R});
    at::Tensor cx = at::floor(x), cy = at::floor(y);
    at::Tensor out = at::zeros({1, R * R}, o);
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        at::Tensor nx = cx + dx, ny = cy + dy;
        at::Tensor idx = (ops::wrap(ny, fs) * fs + ops::wrap(nx, fs)).to(at::kLong).reshape({R * R});
        at::Tensor ox = x - (nx + 0.5 + ops::pick(jx, idx)), oy = y - (ny + 0.5 + ops::pick(jy, idx));
        at::Tensor s = ops::pick(sg, idx);
        out = out + ops::pick(amp, idx) * at::exp(-(ox * ox + oy * oy) / (2.0 * s * s));
      }
    c.outputs = {at::clamp(out, 0.0, 1.0).view({1, 1, R, R}).expand({c.batch, 1, R, R}).contiguous()};
  };
  return t;
}

}  // namespace matgraph::nodes::gaussian_spots_family
