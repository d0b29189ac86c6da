// `normal`: Substance atomic node.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::normal {

NodeType make_normal() {
  NodeType t;
  t.name = "normal";
  t.category = "filter";
  t.doc =
      "Height to tangent-space normal map: n = normalize(-s dh/du, -s dh/dv, 1) with s = intensity / 256 and "
      "the slopes in UV by backward differences (as Substance), stored as n / 2 + 0.5; alpha the height "
      "(input2alpha, the default) or 1; DirectX convention unless inversedy.";
  t.inputs = {def::input("input1", SlotAccept::Gray, "Height map.")};
  t.outputs = {def::output(OutputKindRule::Color, "Normal map (RGB; alpha 1 or the height).")};
  t.params = {
      def::real("intensity", 1.0, 0.0, 256.0,
                "Slope scale: the normal tilts by intensity / 256 x the height's slope in UV (backward differences)."),
      def::boolean("inversedy", false, "false: DirectX (green down); true: OpenGL (green up)."),
      def::boolean("input2alpha", true, "Store the height in the alpha channel (false: alpha 1).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor h = c.in(0);
    // Backward differences in UV units, as Substance (per DiffMat): the slope at a pixel is the
    // step from its left (upper) neighbour.
    const double res = static_cast<double>(c.res);
    at::Tensor du = (h - at::roll(h, {1}, {3})) * res, dv = (h - at::roll(h, {1}, {2})) * res;
    at::Tensor s = c.f4("intensity") * (1.0 / 256.0);
    // Image rows grow downwards (+v). OpenGL's green points up (-v), DirectX's down (+v).
    at::Tensor nx = -s * du;
    at::Tensor ny = c.b("inversedy") ? s * dv : -s * dv;
    at::Tensor nz = at::ones_like(nx);
    at::Tensor len = at::sqrt(nx * nx + ny * ny + nz * nz);
    at::Tensor a = c.b("input2alpha") ? h : at::ones_like(h);
    c.outputs = {at::cat({nx / len * 0.5 + 0.5, ny / len * 0.5 + 0.5, nz / len * 0.5 + 0.5, a}, 1)};
  };
  return t;
}

}  // namespace matgraph::nodes::normal

namespace matgraph {

MATGRAPH_REGISTER_NODES(normal) { registry.add(nodes::normal::make_normal()); }

}  // namespace matgraph
