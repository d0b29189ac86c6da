// `curvature_smooth`: Substance library, filters / effects.
#include <cmath>
#include <vector>

#include "nodes/define.hpp"
#include "nodes/library/filters/normal_map/normal_vectors.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::curvature_smooth {

using namespace nodes::normal_vectors;

// The mean of the clamped backward and forward steps of the red channel along u and the green one along v (down
// the image for DirectX, up for OpenGL), around mid grey.
at::Tensor steps(const at::Tensor& rg, bool opengl) {
  at::Tensor x = rg.narrow(1, 0, 1), y = rg.narrow(1, 1, 1);
  const std::int64_t d = opengl ? 1 : -1;  // Substance's row direction of the green step
  at::Tensor bw = at::cat({x - at::roll(x, {1}, {3}), y - at::roll(y, {-d}, {2})}, 1);
  at::Tensor fw = at::cat({at::roll(x, {-1}, {3}) - x, at::roll(y, {d}, {2}) - y}, 1);
  return (at::clamp(bw, -0.5, 0.5) + at::clamp(fw, -0.5, 0.5)) * 0.5 + 0.5;
}

// A 2^k px image padded circularly by 4 px on every side (Substance's low-frequency tiles).
at::Tensor padded4(const at::Tensor& img) {
  const std::int64_t n = img.size(2);
  return img.repeat({1, 1, 3, 3}).narrow(2, n - 4, n + 8).narrow(3, n - 4, n + 8);
}

// Substance's Curvature Smooth at a power-of-two size of at least 16 px.
at::Tensor curvature_smooth(const at::Tensor& normal, bool opengl) {
  at::Tensor rg = normal.narrow(1, 0, 2);
  std::vector<at::Tensor> mips = {rg};  // down to 16 px by 2 x 2 means
  while (mips.back().size(2) > 16) mips.push_back(at::avg_pool2d(mips.back(), {2, 2}));
  // The four lowest bands, each 16 px: the 2, 4, 8 and 16 px mips tiled, differenced, then zoomed back.
  std::vector<at::Tensor> tiles(4);
  tiles[3] = mips.back();
  for (int i = 2; i >= 0; --i) tiles[i] = padded4(at::avg_pool2d(tiles[i + 1], {2, 2}));
  auto [u, v] = ops::uv_grid(16, rg.options());
  at::Tensor out;
  const double zoom[4] = {8.0, 4.0, 2.0, 1.0};
  for (int i = 0; i < 4; ++i) {
    at::Tensor f = steps(tiles[i], opengl);
    if (zoom[i] > 1.0) f = ops::sample_wrap(f, (u - 0.5) / zoom[i] + 0.5, (v - 0.5) / zoom[i] + 0.5);
    out = i == 0 ? f : at::clamp(out + (f * 2.0 - 1.0) * 0.25, 0.0, 1.0);
  }
  // The finer bands, from 32 px up: each over the band below it brought to its size.
  for (std::size_t k = 0; k + 1 < mips.size(); ++k) {
    const at::Tensor& m = mips[mips.size() - 2 - k];
    at::Tensor f = steps(m, opengl);
    out = at::clamp(ops::resample_wrap(out, m.size(2)) + (f * 2.0 - 1.0) / static_cast<double>(k + 5), 0.0, 1.0);
  }
  // The two channels combined: green + (2 red - 1) / 2.
  return at::clamp(out.narrow(1, 1, 1) + (out.narrow(1, 0, 1) * 2.0 - 1.0) * 0.5, 0.0, 1.0);
}

NodeType make_curvature_smooth() {
  NodeType t;
  t.name = "curvature_smooth";
  t.category = "filter";
  t.doc =
      "Smooth curvature of a normal map, as Substance's graph computes it: the steps of the normal's red along u "
      "and green along v (the mean of the clamped backward and forward differences) on every mip level from the "
      "full size down to 2 px, blended from the coarsest up (add/sub, opacity 1/4 for the four levels up to 16 "
      "px, then 1 / (level + 1)), the red result over the green: mid grey flat, white convex. Sizes that are not "
      "a power of two (or under 16 px) are computed at the nearest power of two of at least 16 px and resampled.";
  t.inputs = {def::input("input", SlotAccept::Color, "Tangent-space normal map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Curvature, mid grey flat; white convex.", "height")};
  t.params = {def::choice("normal_format", kNormalFormats, 0,
                          "Convention of the input: DirectX (green down) or OpenGL (green up).")};
  t.kernel = [](NodeContext& c) {
    const bool opengl = c.i("normal_format") == 1;
    std::int64_t p = 16;
    while (p * 2 <= c.res || (p < c.res && p * 2 - c.res < c.res - p)) p *= 2;  // nearest power of two >= 16
    if (p == c.res) {
      c.outputs = {curvature_smooth(c.in(0), opengl)};
    } else {
      at::Tensor out = curvature_smooth(ops::resample_wrap(c.in(0), p), opengl);
      c.outputs = {p > c.res ? at::adaptive_avg_pool2d(out, {c.res, c.res}) : ops::resample_wrap(out, c.res)};
    }
  };
  return t;
}

}  // namespace matgraph::nodes::curvature_smooth

namespace matgraph {

MATGRAPH_REGISTER_NODES(curvature_smooth) { registry.add(nodes::curvature_smooth::make_curvature_smooth()); }

}  // namespace matgraph
