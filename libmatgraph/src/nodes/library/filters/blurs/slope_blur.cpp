// `slope_blur_grayscale`, `slope_blur_grayscale_2`, `slope_blur`: Substance library, filters / blurs.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::slope_blur {

// Slope blur family. mode: Substance's ids, 5 = max, 6 = min, anything else = blur.
NodeType make_slope_blur(const std::string& name, bool color) {
  NodeType t;
  t.name = name;
  t.category = "filter";
  t.doc =
      "Smears Source along the slope of Effect (as Substance, per DiffMat's measurement): with s = grad(Effect) "
      "x Intensity / (256 Samples) (UV; backward differences), Source is warped Samples times in a row, "
      "w_i(p) = w_{i-1}(p + s(p)), so it flows up the slope Intensity / 256 x slope UV in all; blur averages "
      "w_1 .. w_Samples, max and min fold each w_i in with weight 1/i (out_i = lerp(out_{i-1}, max(out_{i-1}, "
      "w_i), 1/i)).";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to blur."),
              def::input("Effect", SlotAccept::Gray, "Grayscale map whose slope drives the blur.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Blurred image.")};
  t.params = {def::integer("Samples", 8, 1, 64, "Number of warp steps."),
              def::choice("mode", {"blur", "blur_1", "blur_2", "blur_3", "blur_4", "max", "min"}, 0,
                          "Reduction of the steps: Substance's ids, 5 max (lighten), 6 min (darken), others blur."),
              def::real("Intensity", 10.0, 0.0, 64.0, "Length of the smear per unit of Effect slope (x 1/256 UV).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor src = c.in(0), effect = c.in(1);
    const double res = static_cast<double>(c.res);
    const std::int64_t N = std::max<std::int64_t>(1, c.i("Samples"));
    const std::int64_t mode = c.i("mode");
    at::Tensor step = c.f4("Intensity") * (res / (256.0 * static_cast<double>(N)));  // x per-pixel difference
    at::Tensor su = (effect - at::roll(effect, {1}, {3})) * step, sv = (effect - at::roll(effect, {1}, {2})) * step;
    auto [u, v] = ops::uv_grid(c.res, c.options());
    su = u + su;
    sv = v + sv;
    const ops::WrapSampler along_slope(su, sv, c.res, c.res);  // the same reads at every step
    at::Tensor w = src, acc;
    for (std::int64_t i = 1; i <= N; ++i) {
      w = along_slope.apply(w);
      if (!acc.defined()) {
        acc = w;
      } else if (mode == 5 || mode == 6) {
        at::Tensor folded = mode == 5 ? at::maximum(acc, w) : at::minimum(acc, w);
        acc = acc + (folded - acc) / static_cast<double>(i);
      } else {
        acc = acc + w;
      }
    }
    if (mode != 5 && mode != 6) acc = acc / static_cast<double>(N);
    c.outputs = {acc};
  };
  return t;
}

NodeType make_slope_blur_gray() { return make_slope_blur("slope_blur_grayscale", false); }

NodeType make_slope_blur_gray2() { return make_slope_blur("slope_blur_grayscale_2", false); }

NodeType make_slope_blur_color() { return make_slope_blur("slope_blur", true); }

}  // namespace matgraph::nodes::slope_blur

namespace matgraph {

MATGRAPH_REGISTER_NODES(slope_blur) {
  registry.add(nodes::slope_blur::make_slope_blur_gray());
  registry.add(nodes::slope_blur::make_slope_blur_gray2());
  registry.add(nodes::slope_blur::make_slope_blur_color());
}

}  // namespace matgraph
