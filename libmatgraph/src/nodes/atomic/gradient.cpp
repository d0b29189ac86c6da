// `gradient`: Substance atomic node.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::gradient {

NodeType make_gradient_map() {
  NodeType t;
  t.name = "gradient";
  t.category = "adjustment";
  t.doc = "Gradient map: replaces each grey level by the colour of a gradient defined by keys (position, RGBA).";
  t.inputs = {def::input("input1", SlotAccept::Gray, "Grayscale image whose values index the gradient.")};
  t.outputs = {
      def::output(OutputKindRule::ColorSwitch, "Colour (or, with colorswitch off, the keys' first component).")};
  t.params = {
      def::records("gradientrgba", 5, {0, 0, 0, 0, 1, 1, 1, 1, 1, 1}, {0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}, 0, 64,
                   "Gradient keys: [position, r, g, b, a] each; sorted by position when evaluated; with none the node "
                   "converts grey to colour (each channel the input, alpha 1)."),
      def::boolean("colorswitch", true, "true: colour output; false: grayscale output."),
      def::choice("interpmode", {"none", "linear", "smooth"}, 1,
                  "linear interpolates between keys; smooth eases in and out of each key (a cubic with flat "
                  "tangents, a^2 (3 - 2a)); none holds each key's colour up to the next key.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);  // B x 1 x H x W
    at::Tensor keys = c.f("gradientrgba");
    const std::int64_t K = keys.size(1) / 5;
    const bool color_out = c.output_kinds[0] == ChannelKind::Color;
    if (K == 0) {  // no keys: Substance's grey-to-colour conversion
      c.outputs = {color_out ? at::cat({x.expand({-1, 3, -1, -1}), at::ones_like(x)}, 1) : x};
      return;
    }
    keys = keys.view({c.batch, K, 5});
    at::Tensor order = std::get<1>(at::sort(keys.select(2, 0).detach(), 1));
    keys = keys.gather(1, order.unsqueeze(2).expand({c.batch, K, 5}));
    const bool color = c.output_kinds[0] == ChannelKind::Color;
    const std::int64_t C = color ? 4 : 1;
    auto col = [&](std::int64_t k) { return keys.select(1, k).narrow(1, 1, C).view({c.batch, C, 1, 1}); };
    auto pos = [&](std::int64_t k) { return keys.select(1, k).select(1, 0).view({c.batch, 1, 1, 1}); };
    at::Tensor out = col(0).expand({c.batch, C, c.res, c.res});
    for (std::int64_t k = 0; k + 1 < K; ++k) {
      at::Tensor w;
      if (c.i("interpmode") >= 1) {
        w = at::clamp((x - pos(k)) / at::clamp(pos(k + 1) - pos(k), 1e-6, 1.0), 0.0, 1.0);
        if (c.i("interpmode") == 2) w = w * w * (3.0 - 2.0 * w);
      } else {
        w = (x >= pos(k + 1)).to(x.scalar_type());
      }
      out = out + (col(k + 1) - col(k)) * w;
    }
    c.outputs = {out};
  };
  return t;
}

}  // namespace matgraph::nodes::gradient

namespace matgraph {

MATGRAPH_REGISTER_NODES(gradient) {
  registry.add(def::with_test_params(
      nodes::gradient::make_gradient_map(),
      {{"gradientrgba", ParamValue::array({0.1, 0.2, 0.1, 0, 1, 0.6, 0.9, 0.5, 0.3, 0.8, 0.95, 0.3, 0.6, 0.9, 1})}}));
}

}  // namespace matgraph
