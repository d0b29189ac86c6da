#pragma once
// Shared by the node files `curvature.cpp`, `curvature_smooth.cpp`, `hbao.cpp`, `normal_blend.cpp`,
// `normal_color.cpp`, `normal_combine.cpp`, `normal_normalise.cpp`, `normal_to_height.cpp` (internal to the nodes
// area).

#include <array>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::normal_vectors {

inline const std::vector<std::string> kNormalFormats = {"directx", "opengl"};

// A tangent-space normal map (B x C x H x W, RGB in [0,1]) as unit-range components; y in the
// DirectX convention (the `normal` node's default: green = -dh/dv).
struct Normal {
  at::Tensor x, y, z;
};

inline Normal decode(const at::Tensor& img, bool opengl) {
  at::Tensor rgb = img.size(1) >= 3 ? img.narrow(1, 0, 3) : img.expand({img.size(0), 3, img.size(2), img.size(3)});
  rgb = rgb * 2.0 - 1.0;
  Normal n{rgb.narrow(1, 0, 1), rgb.narrow(1, 1, 1), rgb.narrow(1, 2, 1)};
  if (opengl) n.y = -n.y;
  return n;
}

inline Normal normalized(const Normal& n) {
  at::Tensor len = at::sqrt(n.x * n.x + n.y * n.y + n.z * n.z + 1e-12);
  return {n.x / len, n.y / len, n.z / len};
}

inline at::Tensor encode(const Normal& n, bool opengl) {
  at::Tensor y = opengl ? -n.y : n.y;
  return at::cat({n.x * 0.5 + 0.5, y * 0.5 + 0.5, n.z * 0.5 + 0.5, at::ones_like(n.x)}, 1);
}

// Several Gaussian blurs of one image (the same as ops::gaussian_blur) sharing its spectrum.
struct MultiBlur {
  at::Tensor spec, k2;
  std::int64_t h, w;
  at::ScalarType type;
  explicit MultiBlur(const at::Tensor& img) : h(img.size(2)), w(img.size(3)), type(img.scalar_type()) {
    auto [kx, ky] = ops::fft_freqs(h, w, img.options());
    k2 = kx * kx + ky * ky;
    spec = at::fft_rfft2(img);
  }
  at::Tensor operator()(const at::Tensor& sigma) const {
    at::Tensor s = sigma.dim() == 0 ? sigma.view({1, 1, 1, 1}) : sigma.view({-1, 1, 1, 1});
    at::Tensor out = at::fft_irfft2(spec * at::exp(-2.0 * M_PI * M_PI * s * s * k2), std::vector<std::int64_t>{h, w});
    return out.scalar_type() == type ? out : out.to(type);
  }
};

}  // namespace matgraph::nodes::normal_vectors
