// `histogram_range`: Substance library, filters / adjustments.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::histogram_range {

NodeType make_histogram_range() {
  NodeType t;
  t.name = "histogram_range";
  t.category = "adjustment";
  t.doc =
      "Compresses the value range: [0,1] maps linearly to [position - h, position + h], h = min(range / 2, "
      "position, 1 - position), so that the window stays centred on position inside [0,1] (Substance's graph).";
  t.inputs = {def::input("input", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Remapped image.")};
  t.params = {def::real("range", 0.5, 0.0, 1.0, "Width of the output range."),
              def::real("position", 0.5, 0.0, 1.0, "Centre of the output range.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor p = at::clamp(c.f4("position"), 0.0, 1.0);
    at::Tensor h = at::minimum(at::minimum(c.f4("range") * 0.5, p), 1.0 - p);
    at::Tensor lo = p - h, hi = p + h;
    c.outputs = {ops::mix(lo, hi, at::clamp(c.in(0), 0.0, 1.0))};
  };
  return t;
}

}  // namespace matgraph::nodes::histogram_range

namespace matgraph {

MATGRAPH_REGISTER_NODES(histogram_range) { registry.add(nodes::histogram_range::make_histogram_range()); }

}  // namespace matgraph
