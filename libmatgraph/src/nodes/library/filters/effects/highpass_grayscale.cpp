// `highpass_grayscale`: Substance library, filters / effects.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::highpass_grayscale {

NodeType make_highpass() {
  NodeType t;
  t.name = "highpass_grayscale";
  t.category = "filter";
  t.doc =
      "Keeps the detail finer than Radius: 0.5 + input - blur(input), clamped to [0,1], the blur Substance's box "
      "Blur of intensity Radius (a box of side 2 x Radius pixels at 256 px).";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "High-passed image around mid grey.")};
  t.params = {def::real("Radius", 6.0, 0.0, 64.0, "Half the side of the blur's box, pixels at 256 px.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    c.outputs = {at::clamp(x - ops::box_blur(x, c.f4("Radius")) + 0.5, 0.0, 1.0)};
  };
  return t;
}

}  // namespace matgraph::nodes::highpass_grayscale

namespace matgraph {

MATGRAPH_REGISTER_NODES(highpass_grayscale) { registry.add(nodes::highpass_grayscale::make_highpass()); }

}  // namespace matgraph
