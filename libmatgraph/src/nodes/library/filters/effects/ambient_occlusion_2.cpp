// `ambient_occlusion_2`: Substance library, filters / effects.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/library/filters/blurs/blur_hq_passes.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::ambient_occlusion_2 {

using blur_hq_passes::blur_hq_filter;

// Substance's Levels (output range [0,1]): inputs low/high (swapped ranges invert), the midtone gamma
// (1 + 8 |2 mid - 1|)^(+-1); each parameter clamped to [0,1].
at::Tensor levels(const at::Tensor& x, const at::Tensor& low, const at::Tensor& mid, const at::Tensor& high) {
  at::Tensor lo = at::clamp(low, 0.0, 1.0), hi = at::clamp(high, 0.0, 1.0), m = at::clamp(mid, 0.0, 1.0);
  at::Tensor inverted = lo > hi;
  at::Tensor xi = at::where(inverted, 1.0 - x, x), left = at::where(inverted, 1.0 - lo, lo);
  at::Tensor right = at::maximum(at::where(inverted, 1.0 - hi, hi), left + 1e-4);
  at::Tensor g = at::clamp(at::abs(m * 2.0 - 1.0) * 8.0 + 1.0, 1.0, 9.0);
  at::Tensor gamma = at::where(m < 0.5, 1.0 / g, g);
  at::Tensor t = (at::minimum(at::maximum(xi, left), right) - left) / (right - left);
  return at::clamp(at::pow(t + 1e-15, gamma), 0.0, 1.0);
}

// Blend, add_sub mode: bg + (2 fg - 1) x opacity (clamped to [0,1]), clamped.
at::Tensor add_sub(const at::Tensor& fg, const at::Tensor& bg, const at::Tensor& opacity) {
  return at::clamp(bg + (fg * 2.0 - 1.0) * at::clamp(opacity, 0.0, 1.0), 0.0, 1.0);
}

NodeType make_ambient_occlusion_2() {
  NodeType t;
  t.name = "ambient_occlusion_2";
  t.category = "filter";
  t.doc =
      "Ambient occlusion from a height map, as Substance's graph computes it: the inverted height blurred by "
      "spreading x 128 pixels at 256 px (Blur HQ), added to the height and remapped from 0.5, times itself plus "
      "the slope (1 - the blue of a normal map of intensity 16); then split into three frequency bands (the image "
      "and its Blur HQ at half size by 2.2 px and at a quarter size by 3.3 px) and put back with the equalizer's "
      "gains (the low band's midtone (e0 + 1) / 2; the middle band over it, then the fine band over that, by "
      "add/sub blends of opacity e1 + 0.5 and e2 + 0.5); "
      "finally Levels with low, mid and high.";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Height map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Ambient occlusion in [0,1].", "ambient_occlusion")};
  t.params = {
      def::real("spreading", 0.15, 0.0, 1.0, "Reach of the occlusion: spreading x 128 pixels at 256 px."),
      def::vec("equalizer", {0, 0, 0}, -1.0, 1.0, "Gains of the low, medium and high frequency bands (0: as is)."),
      def::vec("levels", {0, 0.5, 1}, 0.0, 1.0, "Levels of the result: low, mid (gamma as Levels), high.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor h = c.in(0);
    at::Tensor eq = c.f("equalizer"), lv = c.f("levels");
    auto e = [&](const at::Tensor& v, int i) { return v.select(1, i).view({c.batch, 1, 1, 1}); };
    at::Tensor half = at::full({}, 0.5, c.options()), one = at::ones({}, c.options()),
               zero = at::zeros({}, c.options());
    at::Tensor spread = blur_hq_filter(1.0 - h, c.f4("spreading") * 128.0);
    at::Tensor ao = levels(at::clamp(spread + h, -1e9, 1.0), half, half, one);
    const double k = 16.0 * static_cast<double>(c.res) / 256.0;
    at::Tensor dx = at::roll(h, {1}, {3}) - h, dy = at::roll(h, {1}, {2}) - h;
    at::Tensor nz = at::rsqrt(1.0 + k * k * (dx * dx + dy * dy)) * 0.5 + 0.5;  // the normal map's blue
    ao = ao * at::clamp(ao + (1.0 - nz), -1e9, 1.0);
    const std::int64_t r1 = std::max<std::int64_t>(c.res / 2, 1), r2 = std::max<std::int64_t>(c.res / 4, 1);
    at::Tensor ao1 = blur_hq_filter(ops::resample_wrap(ao, r1), at::full({}, 2.2, c.options()));
    at::Tensor ao2 = blur_hq_filter(ops::resample_wrap(ao1, r2), at::full({}, 3.3, c.options()));
    at::Tensor band0 = add_sub(ops::resample_wrap(1.0 - ao1, c.res), ao, half);
    at::Tensor band1 = add_sub(ops::resample_wrap(1.0 - ao2, r1), ao1, half);
    ao2 = levels(ao2, zero, (e(eq, 0) + 1.0) * 0.5, one);
    band1 = add_sub(band1, ops::resample_wrap(ao2, r1), e(eq, 1) + 0.5);
    at::Tensor out = add_sub(band0, ops::resample_wrap(band1, c.res), e(eq, 2) + 0.5);
    c.outputs = {levels(out, e(lv, 0), e(lv, 1), e(lv, 2))};
  };
  return t;
}

}  // namespace matgraph::nodes::ambient_occlusion_2

namespace matgraph {

MATGRAPH_REGISTER_NODES(ambient_occlusion_2) {
  registry.add(def::with_test_params(nodes::ambient_occlusion_2::make_ambient_occlusion_2(),
                                     {{"equalizer", ParamValue::vec({0.1, -0.2, 0.3})},
                                      {"levels", ParamValue::vec({0.05, 0.45, 0.95})},
                                      {"spreading", ParamValue::real(0.1)}}));
}

}  // namespace matgraph
