#pragma once
// Shared by the node files `non_uniform_blur_grayscale.cpp`, `bevel.cpp` (internal to the nodes area).

#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::non_uniform_passes {

// Substance's Non-Uniform Blur as its graph computes it: each pass averages the image with `blades` copies of it
// displaced by effect x intensity / 256 (UV) towards points of an ellipse along `angle` (turns; anisotropy
// flattens it, asymmetry pulls its back half in), turned a little from pass to pass; min(samples, ceil(pi
// intensity)) passes run one after the other, the reach shrinking as exp(-2 j sqrt(ln 1000 / e) / passes).
// intensity, anisotropy, asymmetry, angle: B x 1 x 1 x 1.
inline at::Tensor non_uniform_blur(at::Tensor img, const at::Tensor& effect, std::int64_t samples, std::int64_t blades,
                                   const at::Tensor& intensity, const at::Tensor& anisotropy,
                                   const at::Tensor& asymmetry, const at::Tensor& angle) {
  auto [u, v] = ops::uv_grid(img.size(3), img.options());
  samples = std::clamp<std::int64_t>(samples, 1, 16);
  blades = std::clamp<std::int64_t>(blades, 1, 9);
  at::Tensor passes = at::clamp(at::ceil(intensity.detach() * M_PI), 1.0, static_cast<double>(samples));
  const auto most = static_cast<std::int64_t>(passes.max().item<double>());
  at::Tensor a = angle * (-2.0 * M_PI);
  at::Tensor sa = at::sin(a), ca = at::cos(a);
  at::Tensor flat = 1.0 - anisotropy, back = at::clamp(asymmetry * 0.5, 0.0, 1e9);
  const double shrink = std::sqrt(std::log(1e3) / std::exp(1.0));
  for (std::int64_t j = 0; j < most; ++j) {
    at::Tensor reach = intensity * at::exp(-2.0 * static_cast<double>(j) * shrink / passes) / 256.0 * effect;
    const double turn = 1.0 / static_cast<double>(samples * (j + 1));
    at::Tensor out = img;
    for (std::int64_t i = 1; i <= blades; ++i) {
      const double th = (static_cast<double>(i) / static_cast<double>(blades) + turn) * 2.0 * M_PI;
      at::Tensor f1 = flat * std::sin(th), f2 = back * (std::abs(std::cos(th)) - std::cos(th)) + std::cos(th);
      at::Tensor du = reach * (sa * f1 + ca * f2), dv = reach * (ca * f1 - sa * f2);
      out = ops::mix(out, ops::sample_wrap(img, u + du, v + dv), at::full({}, 1.0 / static_cast<double>(i + 1)));
    }
    img = j == 0 ? out : at::where(passes > static_cast<double>(j), out, img);
  }
  return img;
}

}  // namespace matgraph::nodes::non_uniform_passes
