#pragma once
// Shared by the node files `blur_hq.cpp`, `ambient_occlusion_2.cpp`, `bevel.cpp`, `make_it_tile_photo_grayscale.cpp`
// (internal to the nodes area).

#include <cmath>
#include <initializer_list>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::blur_hq_passes {

// Substance's Blur HQ as its graph computes it: four Directional Blurs one after the other, each of half-length
// 0.66 x intensity pixels at 256 px (B x 1 x 1 x 1), at 0, 1/8, 1/4 and 7/8 of a turn; high quality averages
// that with four more at the sixteenths between.
inline at::Tensor blur_hq_filter(const at::Tensor& img, const at::Tensor& intensity, bool high = false) {
  at::Tensor reach = intensity * 0.66;
  auto passes = [&](std::initializer_list<double> turns) {
    at::Tensor x = img;
    for (double a : turns) x = ops::directional_blur(x, reach, at::full({}, a, img.options()));
    return x;
  };
  at::Tensor out = passes({0.0, 0.125, 0.25, 0.875});
  if (high) out = 0.5 * (out + passes({0.0625, 0.4375, 0.1875, 0.3125}));
  return out;
}

}  // namespace matgraph::nodes::blur_hq_passes
