// `grayscaleconversion`: Substance atomic node.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::grayscaleconversion {

NodeType make_grayscale() {
  NodeType t;
  t.name = "grayscaleconversion";
  t.category = "adjustment";
  t.doc = "Converts a colour image to grayscale as a weighted sum of its channels.";
  t.inputs = {def::input("input1", SlotAccept::Color, "Colour image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Grayscale image, clamped to [0,1].")};
  t.params = {def::vec("channelsweights", {0.33, 0.33, 0.33, 0.0}, 0.0, 1.0,
                       "Weights of R, G, B and A (Substance's default 0.33 each: white becomes 0.99).")};
  t.kernel = [](NodeContext& c) { c.outputs = {at::clamp(ops::to_gray(c.in(0), c.f("channelsweights")), 0.0, 1.0)}; };
  return t;
}

}  // namespace matgraph::nodes::grayscaleconversion

namespace matgraph {

MATGRAPH_REGISTER_NODES(grayscaleconversion) { registry.add(nodes::grayscaleconversion::make_grayscale()); }

}  // namespace matgraph
