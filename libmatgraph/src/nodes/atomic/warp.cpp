// `warp`: Substance atomic node.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::warp {

NodeType make_warp() {
  NodeType t;
  t.name = "warp";
  t.category = "filter";
  t.doc =
      "Displaces the input along the gradient of a grayscale map: offset = intensity x grad(inputgradient) / 256, "
      "the gradient in UV units (so the warp is the same at every resolution) from backward differences, "
      "(m[x] - m[x - 1]) R, as Substance reads it.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to warp."),
              def::input("inputgradient", SlotAccept::Gray, "Grayscale map whose slopes drive the displacement.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Warped image.")};
  t.params = {def::real("intensity", 1.0, -64.0, 64.0, "Displacement strength (negative: against the slope).")};
  t.kernel = [](NodeContext& c) {
    auto [du, dv] = ops::backward_gradient_wrap(c.in(1));
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor k = c.f4("intensity") / 256.0;
    c.outputs = {ops::sample_wrap(c.in(0), u + k * du, v + k * dv)};
  };
  return t;
}

}  // namespace matgraph::nodes::warp

namespace matgraph {

MATGRAPH_REGISTER_NODES(warp) {
  registry.add(def::with_test_params(nodes::warp::make_warp(), {{"intensity", ParamValue::real(2)}}));
}

}  // namespace matgraph
