// `blur`: Substance atomic node.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::blur {

NodeType make_blur() {
  NodeType t;
  t.name = "blur";
  t.category = "filter";
  t.doc =
      "Blur: a box of side 2 x intensity pixels at 256 px along each axis (its end pixels weighted by how much of "
      "them it covers), wrapping around; the same fraction of the tile at every resolution.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to blur.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Blurred image.")};
  t.params = {def::real("intensity", 10.0, 0.0, 256.0, "Half the side of the box, in pixels at 256 px.")};
  t.kernel = [](NodeContext& c) { c.outputs = {ops::box_blur(c.in(0), c.f4("intensity"))}; };
  return t;
}

}  // namespace matgraph::nodes::blur

namespace matgraph {

MATGRAPH_REGISTER_NODES(blur) {
  registry.add(def::with_test_params(nodes::blur::make_blur(), {{"intensity", ParamValue::real(6)}}));
}

}  // namespace matgraph
