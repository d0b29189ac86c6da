// `bevel`: Substance library, filters / effects.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/library/filters/blurs/blur_hq_passes.hpp"
#include "nodes/library/filters/blurs/non_uniform_passes.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::bevel {

// Substance's Distance without a source: 1 on the shapes (m above 0.5), falling linearly to 0 at `reach` pixels
// (between pixel centres); a reach of a pixel or less leaves the thresholded mask.
at::Tensor falloff(const at::Tensor& m, const at::Tensor& reach) {
  at::Tensor mask = m.detach() > 0.5;
  at::Tensor d = ops::distance_transform_wrap(mask).distance.to(m.scalar_type());
  at::Tensor f = at::clamp(1.0 - d / at::clamp(reach, 1e-9, 1e9), 0.0, 1.0);
  return at::where(reach <= 1.0, mask.to(m.scalar_type()), f);
}

// A tangent-space normal (DirectX) from the slope by backward (forward: false) differences, Substance's scale
// k = intensity x R / 256 per pixel step, encoded n / 2 + 0.5 (RGB).
at::Tensor encoded_normal(const at::Tensor& h, const at::Tensor& k, bool backward) {
  const std::int64_t s = backward ? 1 : -1;
  at::Tensor nx = (at::roll(h, {s}, {3}) - h) * k * static_cast<double>(s);
  at::Tensor ny = (at::roll(h, {s}, {2}) - h) * k * static_cast<double>(s);
  at::Tensor len = at::sqrt(nx * nx + ny * ny + 1.0);
  return at::cat({nx / len * 0.5 + 0.5, ny / len * 0.5 + 0.5, 1.0 / len * 0.5 + 0.5}, 1);
}

NodeType make_bevel() {
  NodeType t;
  t.name = "bevel";
  t.category = "filter";
  t.doc =
      "Bevels the shapes of a mask (input above 0.5), as Substance's graph does: a positive distance ramps the "
      "height down outside the shapes, from 1 at their edge to 0 at distance x 128 pixels at 256 px; a negative "
      "one ramps it inside, from 0 at the edge. Smoothing then blurs it (non_uniform_blur: Non-Uniform Blur of "
      "intensity smoothing over the ramp, else Blur HQ). The normal map averages the normals of backward and "
      "forward slopes (intensity normal_intensity / 256 per unit of UV slope, DirectX).";
  t.inputs = {def::input("input", SlotAccept::Gray, "Shapes (mask thresholded at 0.5).")};
  t.outputs = {def::output(OutputKindRule::Color, "Normal map of the height.", "normal"),
               def::output(OutputKindRule::Gray, "Bevelled height in [0,1].", "height")};
  t.params = {def::real("distance", 0.5, -1.0, 1.0,
                        "Reach of the bevel: x 128 pixels at 256 px; positive outside the shapes, negative inside."),
              def::real("smoothing", 0.0, 0.0, 5.0, "Blur of the bevelled height, pixels at 256 px."),
              def::boolean("non_uniform_blur", true, "Smooth with a non-uniform blur that spares the flat background."),
              def::real("normal_intensity", 10.0, 0.0, 64.0,
                        "Slope scale of the normal map (as the normal node's intensity).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor in = c.in(0), D = c.f4("distance");
    const double half_res = static_cast<double>(c.res) / 2.0;  // distance x 128 px at 256 px, in pixels
    at::Tensor outside = falloff(in, D * half_res), inside = 1.0 - falloff(1.0 - in, -D * half_res);
    at::Tensor h = at::where(D > 0, outside, at::where(D < 0, inside, in));
    at::Tensor smoothing = c.f4("smoothing");
    if (smoothing.max().item<double>() > 0.0) {
      at::Tensor smooth;
      if (c.b("non_uniform_blur")) {
        at::Tensor effect = at::clamp(ops::box_blur(h, at::full({}, 0.5, c.options())) / 0.0214, 0.0, 1.0);
        at::Tensor zero = at::zeros({}, c.options());
        smooth = non_uniform_passes::non_uniform_blur(h, effect, 6, 5, smoothing, zero, zero, zero);
      } else {
        smooth = blur_hq_passes::blur_hq_filter(h, smoothing);
      }
      h = at::where(smoothing > 0, smooth, h);
    }
    at::Tensor k = c.f4("normal_intensity") * (static_cast<double>(c.res) / 256.0);
    at::Tensor n = (encoded_normal(h, k, true) + encoded_normal(h, k, false)) * 0.5;
    c.outputs = {at::cat({n, at::ones_like(h)}, 1), h};
  };
  return t;
}

}  // namespace matgraph::nodes::bevel

namespace matgraph {

MATGRAPH_REGISTER_NODES(bevel) {
  registry.add(def::with_test_params(nodes::bevel::make_bevel(), {{"distance", ParamValue::real(0.3)},
                                                                  {"normal_intensity", ParamValue::real(8)},
                                                                  {"smoothing", ParamValue::real(0.3)}}));
}

}  // namespace matgraph
