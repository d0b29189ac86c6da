// `contrast_luminosity_grayscale`, `contrast_luminosity`: Substance library, filters / adjustments.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/library/filters/adjustments/adjust_common.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::contrast_luminosity {

using namespace nodes::adjust_common;

NodeType make_contrast_luminosity(bool color) {
  NodeType t;
  t.name = color ? "contrast_luminosity" : "contrast_luminosity_grayscale";
  t.category = "adjustment";
  t.doc =
      "Substance's Levels inside: positive Contrast narrows the input range to [Contrast / 2, 1 - Contrast / 2], "
      "negative Contrast narrows the output range to [|Contrast| / 2, 1 - |Contrast| / 2] (both around mid "
      "grey); Luminosity then moves both output ends by its value, each clamped to [0,1], so that a negative "
      "Luminosity darkens by scaling towards black and a positive one brightens towards white" +
      std::string(color ? " (alpha passes through)" : "") + ".";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to adjust.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Adjusted image.")};
  t.params = {def::real("Contrast", 0.0, -1.0, 1.0, "Contrast: positive steepens, negative flattens towards grey."),
              def::real("Luminosity", 0.0, -1.0, 1.0, "Brightness offset.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor k = c.f4("Contrast"), l = c.f4("Luminosity");
    at::Tensor lo = at::clamp(k * 0.5, 0.0, 0.5), hi = at::maximum(at::clamp(1.0 - k * 0.5, 0.5, 1.0), lo + 1e-4);
    at::Tensor half = at::clamp(k, -1e9, 0.0).abs() * 0.5;
    at::Tensor out_lo = at::clamp(half + l, 0.0, 1.0), out_hi = at::clamp(l + 1.0 - half, 0.0, 1.0);
    c.outputs = {on_rgb(c.in(0), [&](const at::Tensor& x) {
      return at::clamp(ops::mix(out_lo, out_hi, at::clamp((x - lo) / (hi - lo), 0.0, 1.0)), 0.0, 1.0);
    })};
  };
  return t;
}

NodeType make_cl_gray() { return make_contrast_luminosity(false); }

NodeType make_cl_color() { return make_contrast_luminosity(true); }

}  // namespace matgraph::nodes::contrast_luminosity

namespace matgraph {

MATGRAPH_REGISTER_NODES(contrast_luminosity) {
  registry.add(def::with_test_params(nodes::contrast_luminosity::make_cl_gray(),
                                     {{"Contrast", ParamValue::real(0.2)}, {"Luminosity", ParamValue::real(0.05)}}));
  registry.add(def::with_test_params(nodes::contrast_luminosity::make_cl_color(),
                                     {{"Contrast", ParamValue::real(0.2)}, {"Luminosity", ParamValue::real(0.05)}}));
}

}  // namespace matgraph
