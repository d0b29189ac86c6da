// `dirmotionblur`: Substance atomic node.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::dirmotionblur {

NodeType make_dirmotionblur() {
  NodeType t;
  t.name = "dirmotionblur";
  t.category = "filter";
  t.doc =
      "Directional Blur: averages the input over a centred segment of half-length intensity pixels at 256 px "
      "along the direction mblurangle (turns), its end pixels weighted by their coverage; off the axes the line "
      "is drawn with Substance's three-row kernel (three by three for short lines). Wraps around; clamped to "
      "[0,1].";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to blur.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Blurred image.")};
  t.params = {def::real("intensity", 10.0, 0.0, 256.0, "Half length of the blur segment, in pixels at 256 px."),
              def::real("mblurangle", 0.0, -8.0, 8.0, "Direction of the blur in turns: 0 horizontal, 0.25 vertical.")};
  t.kernel = [](NodeContext& c) {
    c.outputs = {ops::directional_blur(c.in(0), c.f4("intensity"), c.f4("mblurangle"))};
  };
  return t;
}

}  // namespace matgraph::nodes::dirmotionblur

namespace matgraph {

MATGRAPH_REGISTER_NODES(dirmotionblur) {
  registry.add(
      def::with_test_params(nodes::dirmotionblur::make_dirmotionblur(), {{"mblurangle", ParamValue::real(0.1)}}));
}

}  // namespace matgraph
