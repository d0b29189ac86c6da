// Substance's Directional Blur (the atomic node), as a periodic convolution kernel per batch item.
#include <cmath>
#include <vector>

#include "nodes/ops.hpp"

namespace matgraph::ops {
namespace {

// One weighted tap of the kernel: out(p) += weight x in(p + (dy, dx)).
struct Tap {
  std::int64_t dy, dx;
  at::Tensor weight;  // 0-dim
};

// The taps of one blur. `intensity` (pixels at this resolution) and `angle` (turns) are 0-dim tensors: the
// weights stay differentiable in both; the kernel's shape follows their values.
std::vector<Tap> blur_taps(const at::Tensor& intensity, const at::Tensor& angle) {
  std::vector<Tap> taps;
  const double a_raw = angle.item<double>();
  const double a_mod = a_raw - std::floor(a_raw / 0.5) * 0.5;  // in [0, 0.5)
  const bool vertical = a_mod >= 0.125 && a_mod<0.375, invert = a_mod> 0.25;
  at::Tensor a = angle - std::floor(a_raw / 0.5) * 0.5;
  if (a_mod >= 0.375) a = a - 0.5;
  if (vertical) a = 0.25 - a;
  a = at::abs(a) * (2.0 * M_PI);  // within [0, pi/4] of the blur's main axis
  at::Tensor ix = (intensity - 0.5) * at::cos(a);
  const double ix_c = ix.item<double>();
  const auto radius = static_cast<std::int64_t>(std::ceil(ix_c));
  const std::int64_t len = 2 * radius + 1;
  std::vector<at::Tensor> w;  // weight of column j (offset j - radius along the main axis)
  for (std::int64_t j = 0; j < len; ++j)
    w.push_back(at::clamp(ix + static_cast<double>(1 - std::abs(j - radius)), 0.0, 1.0));
  // (row, column) of a kernel stored along the main axis -> the image displacement.
  auto place = [&](std::int64_t across, std::int64_t along, const at::Tensor& weight) {
    taps.push_back(vertical ? Tap{along, across, weight} : Tap{across, along, weight});
  };
  const double nearest_axis = std::min({std::abs(a_mod), std::abs(a_mod - 0.25), std::abs(a_mod - 0.5)});
  if (nearest_axis < 1e-8) {  // along an axis: one row
    at::Tensor sum = w[0];
    for (std::int64_t j = 1; j < len; ++j) sum = sum + w[j];
    for (std::int64_t j = 0; j < len; ++j) place(0, j - radius, w[j] / sum);
    return taps;
  }
  at::Tensor tan = at::tan(a);
  std::vector<std::vector<at::Tensor>> k(3, std::vector<at::Tensor>(static_cast<std::size_t>(len)));
  std::vector<std::int64_t> shift(static_cast<std::size_t>(len), 0);  // whole pixels across the axis, per column
  at::Tensor zero = at::zeros_like(tan);
  if (ix_c <= 1.0) {  // a 3 x 3 kernel: the diagonal corners weigh tan, the row's ends 1 - tan
    k[0] = {tan, zero, zero};
    k[1] = {1.0 - tan, at::ones_like(tan), 1.0 - tan};
    k[2] = {zero, zero, tan};
  } else {  // three rows, the line between them interpolated, each column shifted by its whole pixels
    const at::Tensor norm = tan * (tan - 2.0) + 2.0;
    for (std::int64_t j = 0; j < len; ++j) {
      at::Tensor x = (static_cast<double>(j - radius) + 0.5) * tan;
      const double x_c = x.item<double>();
      at::Tensor f = x - std::floor(x_c);
      shift[static_cast<std::size_t>(j)] = static_cast<std::int64_t>(std::floor(x_c));
      // Left profile (tan, 2 - tan, 0) towards the right one (0, tan, 2 - tan) by the fraction f.
      k[0][j] = tan * (1.0 - f) / norm;
      k[1][j] = ((2.0 - tan) * (1.0 - f) + tan * f) / norm;
      k[2][j] = (2.0 - tan) * f / norm;
    }
  }
  at::Tensor sum = zero;
  for (int i = 0; i < 3; ++i)
    for (std::int64_t j = 0; j < len; ++j) {
      k[i][j] = k[i][j] * w[j];
      sum = sum + k[i][j];
    }
  for (int i = 0; i < 3; ++i)
    for (std::int64_t j = 0; j < len; ++j) {
      // invert: the kernel flipped across the axis, its shifts negated.
      const int row = invert ? 2 - i : i;
      const std::int64_t s = invert ? -shift[j] : shift[j];
      place(row - 1 + s, j - radius, k[i][j] / sum);
    }
  return taps;
}

}  // namespace

at::Tensor directional_blur(const at::Tensor& img, const at::Tensor& intensity, const at::Tensor& angle) {
  const std::int64_t H = img.size(2), W = img.size(3);
  at::Tensor in = intensity.reshape({-1}), an = angle.reshape({-1});
  const std::int64_t B = std::max({img.size(0), in.size(0), an.size(0)});
  std::vector<at::Tensor> items;
  for (std::int64_t b = 0; b < B; ++b) {
    at::Tensor item = img.narrow(0, img.size(0) == 1 ? 0 : b, 1);
    at::Tensor i = in[in.size(0) == 1 ? 0 : b] * (static_cast<double>(H) / 256.0);
    if (i.item<double>() <= 0.5) {  // under half a pixel: no blur
      items.push_back(item);
      continue;
    }
    std::vector<Tap> taps = blur_taps(i, an[an.size(0) == 1 ? 0 : b]);
    // The kernel image: out = in convolved with k, k(-d) = weight of the tap at displacement d.
    std::vector<std::int64_t> index;
    std::vector<at::Tensor> weights;
    for (const Tap& t : taps) {
      const std::int64_t y = ((-t.dy) % H + H) % H, x = ((-t.dx) % W + W) % W;
      index.push_back(y * W + x);
      weights.push_back(t.weight.to(img.scalar_type()));
    }
    at::Tensor kernel = at::zeros({H * W}, img.options())
                            .index_add(0, at::tensor(index, at::TensorOptions().dtype(at::kLong)), at::stack(weights))
                            .view({1, 1, H, W});
    items.push_back(at::clamp(fft_filter(item, at::fft_rfft2(kernel)), 0.0, 1.0));
  }
  return B == 1 ? items[0] : at::cat(items, 0);
}

}  // namespace matgraph::ops
