// `emboss`: Substance atomic node.
#include <cmath>

#include "nodes/atomic/alpha_split.hpp"
#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::emboss {

using namespace nodes::alpha_split;

NodeType make_emboss() {
  NodeType t;
  t.name = "emboss";
  t.category = "filter";
  t.doc =
      "Emboss: lights the input by the slopes of a height map. For each axis, s = intensity / 256 x l x dh "
      "(l the light direction (cos, sin) of lightangle turns, dh the height's slope in UV, by backward "
      "differences as Substance reads it); a positive s adds "
      "s x highlightcolor, a negative one subtracts |s| x (1 - shadowcolor). Clamped to [0,1]; alpha passes through.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to light (a uniform grey gives a classic emboss)."),
              def::input("inputgradient", SlotAccept::Gray, "Height map whose slopes catch the light.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Embossed image.")};
  t.params = {def::real("intensity", 5.0, 0.0, 256.0, "Slope multiplier: the light's strength."),
              def::real("lightangle", 0.0, -8.0, 8.0, "Direction of the light in turns (0 along +u, 0.25 along +v)."),
              def::vec("highlightcolor", {1, 1, 1, 1}, 0.0, 1.0,
                       "Colour added on slopes facing the light (RGBA; grayscale uses the first)."),
              def::vec("shadowcolor", {0, 0, 0, 0}, 0.0, 1.0,
                       "Colour of slopes facing away: black darkens fully, white not at all.")};
  t.kernel = [](NodeContext& c) {
    auto [rgb, alpha] = split_alpha(c.in(0));
    const std::int64_t C = rgb.size(1);
    auto [du, dv] = ops::backward_gradient_wrap(c.in(1));
    at::Tensor a = c.f4("lightangle") * (2.0 * M_PI);
    at::Tensor k = c.f4("intensity") / 256.0;
    at::Tensor hl = ops::per_channel(c, "highlightcolor", C), sh = ops::per_channel(c, "shadowcolor", C);
    at::Tensor offset;
    for (const at::Tensor& s : {k * at::cos(a) * du, k * at::sin(a) * dv}) {
      at::Tensor term = at::relu(s) * hl - at::relu(-s) * (1.0 - sh);
      offset = offset.defined() ? offset + term : term;
    }
    c.outputs = {join_alpha(at::clamp(rgb + offset, 0.0, 1.0), alpha)};
  };
  return t;
}

}  // namespace matgraph::nodes::emboss

namespace matgraph {

MATGRAPH_REGISTER_NODES(emboss) {
  registry.add(
      def::with_test_params(nodes::emboss::make_emboss(), {{"highlightcolor", ParamValue::vec({0.9, 0.8, 0.7, 1})},
                                                           {"lightangle", ParamValue::real(0.1)},
                                                           {"shadowcolor", ParamValue::vec({0.1, 0.2, 0.3, 0})}}));
}

}  // namespace matgraph
