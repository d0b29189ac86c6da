#pragma once
// Shared by the node files `blur_hq.cpp`, `ambient_occlusion_2.cpp`, `make_it_tile_photo_grayscale.cpp` (internal to
// the nodes area).

#include <cmath>
#include <initializer_list>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::blur_hq_passes {

// Substance's Blur HQ as its graph computes it: four Directional Blurs one after the other, each a centred segment
// of half-length 0.66 x intensity pixels at 256 px, at 0, 1/8, 1/4 and 7/8 of a turn; high quality averages that
// with four more at the sixteenths between. Computed as one periodic Fourier filter (the product of the segments'
// transfer functions), so it wraps exactly and is differentiable in intensity (B x 1 x 1 x 1).
inline at::Tensor blur_hq_filter(const at::Tensor& img, const at::Tensor& intensity, bool high = false) {
  auto [kx, ky] = ops::fft_freqs(img.size(2), img.size(3), img.options());
  at::Tensor length = intensity * (2.0 * 0.66 / 256.0);
  auto passes = [&](std::initializer_list<double> turns) {
    at::Tensor t = at::ones({}, img.options());
    for (double a : turns) t = t * at::sinc(length * (kx * std::cos(2.0 * M_PI * a) + ky * std::sin(2.0 * M_PI * a)));
    return t;
  };
  at::Tensor transfer = passes({0.0, 0.125, 0.25, 0.875});
  if (high) transfer = 0.5 * (transfer + passes({0.0625, 0.4375, 0.1875, 0.3125}));
  return ops::fft_filter(img, transfer);
}

}  // namespace matgraph::nodes::blur_hq_passes
