// `edge_detect`: Substance library, filters / effects.
#include <algorithm>
#include <cmath>
#include <vector>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::edge_detect {

// Substance's Blur (atomic, box) of one pixel at 256 px, per axis: side 2 i pixels with i = R / 256, the ends
// weighted by their coverage (at 256 px the kernel (1/4, 1/2, 1/4)). Below 256 px that box would be narrower
// than a pixel: (a, 1 - 2a, a) with a = i^2 / 4 keeps its variance in UV (0.5 px^2 at 256 px). Wrapped.
at::Tensor box_blur(const at::Tensor& x, double i) {
  std::vector<double> w;
  if (i <= 1.0) {
    w = {1.0 - i * i / 2.0, i * i / 4.0};
  } else {
    const int radius = static_cast<int>(std::ceil(i + 0.5)) - 1;
    for (int k = 0; k <= radius; ++k) w.push_back(std::clamp(i + 0.5 - k, 0.0, 1.0) / (2.0 * i));
  }
  auto along = [&](const at::Tensor& t, std::int64_t dim) {
    at::Tensor out = t * w[0];
    for (std::size_t k = 1; k < w.size(); ++k) {
      const auto s = static_cast<std::int64_t>(k);
      out = out + (at::roll(t, {s}, {dim}) + at::roll(t, {-s}, {dim})) * w[k];
    }
    return out;
  };
  return at::clamp(along(along(x, 3), 2), 0.0, 1.0);
}

// Substance's Distance with the mask as its own source, combine off: a pixel closer than `reach` pixels
// (between pixel centres) to a shape pixel (above 0.5) takes the nearest shape pixel's value, the others keep
// their own. Two images travel together: `hard`, which decides the shapes and takes the nearest value exactly
// where the distance is below the reach, and `soft` (the output), equal to it except that the last 0.05 px of
// the reach blend in, so that the widths have a gradient. Shapes never depend on the blend, so a small change
// of a width moves values smoothly and never adds or removes a shape.
struct Pair {
  at::Tensor soft, hard;
};

Pair dilate(const Pair& m, const at::Tensor& reach_px) {
  if (reach_px.max().item<double>() <= 1.0) return m;  // no pixel but the shapes' own is that close
  const std::int64_t B = std::max({m.soft.size(0), m.hard.size(0), reach_px.size(0)}), H = m.soft.size(2),
                     W = m.soft.size(3);
  at::Tensor soft = m.soft.expand({B, 1, H, W}).contiguous(), hard = m.hard.expand({B, 1, H, W}).contiguous();
  ops::DistanceField df = ops::distance_transform_wrap(hard.detach() > 0.5);
  at::Tensor dist = df.distance.to(soft.scalar_type());
  at::Tensor w = at::clamp((reach_px - dist) / 0.05, 0.0, 1.0);
  return {soft + (ops::nearest_site_values(soft, df) - soft) * w,
          at::where(dist < reach_px, ops::nearest_site_values(hard, df), hard)};
}

// ceil(r), continuous: it rises from k to k + 1 over (k, k + 0.01] and is flat elsewhere.
at::Tensor soft_ceil(const at::Tensor& r) {
  at::Tensor k = at::floor(r.detach());
  return k + at::clamp((r - k) / 0.01, 0.0, 1.0);
}

NodeType make_edge_detect() {
  NodeType t;
  t.name = "edge_detect";
  t.category = "filter";
  t.doc =
      "Black lines on white along the contours of the input's shapes (`invert`: white on black), as Substance's "
      "graph computes them at 256 px: where the input differs from its blur of one pixel by more than "
      "0.002 x 0.05 it is an edge, fully one from (tolerance + 0.2) x 0.01 x 0.05; the edges are widened by "
      "edge_width - 1 pixels, then closed (dilated, inverted, dilated) by ceil(edge_roundness) pixels. Every "
      "length is in pixels at 256 px and scales with the resolution, the blur included (Substance keeps it at one "
      "pixel of any size; here smooth inputs give the same edges at every size), so the lines are two pixels "
      "wide at 256 px, 2 R / 256 above, and at least two pixels below. A widening of one pixel or less changes "
      "nothing. The widths act in whole pixels except for the last 0.05 px of their reach, where their gradient "
      "lives.";
  t.inputs = {def::input("input", SlotAccept::Gray, "Grayscale shapes.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Edge mask in [0,1]: 0 on the edges, 1 elsewhere.")};
  t.params = {def::real("edge_width", 2.0, 1.0, 16.0, "Width of the edges, pixels at 256 px."),
              def::real("edge_roundness", 4.0, 0.0, 16.0,
                        "Rounds and merges the edges (a morphological closing), pixels at 256 px."),
              def::real("tolerance", 0.0, 0.0, 1.0,
                        "Raises the contrast an edge needs to reach full strength (higher: fewer, softer edges)."),
              def::boolean("invert", false, "White edges on black.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    const double px = static_cast<double>(c.res) / 256.0;
    at::Tensor e = at::clamp((x - box_blur(x, px)).abs() / 0.05, 0.0, 1.0);
    const double lo = 0.002;
    at::Tensor right = at::clamp((at::clamp(c.f4("tolerance"), 0.0, 1.0) + 0.2) * 0.01, lo + 1e-4, 1.0);
    e = (at::minimum(at::clamp(e, lo, 1.0), right) - lo) / (right - lo);
    Pair d = dilate({e, e}, at::clamp(c.f4("edge_width") - 1.0, 0.0, 1e9) * px);
    at::Tensor round = soft_ceil(at::clamp(c.f4("edge_roundness"), 0.0, 1e9)) * px;
    d = dilate(d, round);
    d = dilate({1.0 - d.soft, 1.0 - d.hard}, round);
    c.outputs = {c.b("invert") ? 1.0 - d.soft : d.soft};
  };
  return t;
}

}  // namespace matgraph::nodes::edge_detect

namespace matgraph {

// Test settings where every width has a gradient at the harness's 32 px: a reach of 1.01 px (edge_width) and
// 1.0125 px (edge_roundness) just past the 4-neighbours' distance, and a tolerance ramp over 0.002..0.005.
MATGRAPH_REGISTER_NODES(edge_detect) {
  registry.add(
      def::with_test_params(nodes::edge_detect::make_edge_detect(), {{"edge_roundness", ParamValue::real(8.001)},
                                                                     {"edge_width", ParamValue::real(9.08)},
                                                                     {"tolerance", ParamValue::real(0.3)}}));
}

}  // namespace matgraph
