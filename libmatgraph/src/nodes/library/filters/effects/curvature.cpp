// `curvature`: Substance library, filters / effects.
#include <array>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/library/filters/normal_map/normal_vectors.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::curvature {

using namespace nodes::normal_vectors;

// ---- Curvature ----------------------------------------------------------------------------------

NodeType make_curvature() {
  NodeType t;
  t.name = "curvature";
  t.category = "filter";
  t.doc =
      "Curvature of a normal map, as Substance's graph computes it: two embosses of mid grey by the change of the "
      "normal's red along u and of its green along v (forward differences, 0.8 x intensity per unit of encoded "
      "normal per pixel at 256 px, the same per UV at any size), each clamped, added around mid grey: white "
      "convex, black concave. OpenGL maps flip the green term.";
  t.inputs = {def::input("Input", SlotAccept::Color, "Tangent-space normal map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Curvature, mid grey flat.", "Output")};
  t.params = {def::choice("normal_format", kNormalFormats, 0,
                          "Convention of the input: DirectX (green down) or OpenGL (green up)."),
              def::real("intensity", 1.0, 0.0, 16.0, "Gain of the curvature.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor n = c.in(0), k = c.f4("intensity") * (0.8 * static_cast<double>(c.res) / 256.0);
    at::Tensor r = n.narrow(1, 0, 1), g = n.narrow(1, 1, 1);
    at::Tensor ex = at::clamp(0.5 + k * (at::roll(r, {-1}, {3}) - r), 0.0, 1.0);
    const double sign = c.i("normal_format") == 1 ? -1.0 : 1.0;
    at::Tensor ey = at::clamp(0.5 + sign * k * (at::roll(g, {-1}, {2}) - g), 0.0, 1.0);
    c.outputs = {at::clamp(ey + ex - 0.5, 0.0, 1.0)};
  };
  return t;
}

}  // namespace matgraph::nodes::curvature

namespace matgraph {

MATGRAPH_REGISTER_NODES(curvature) { registry.add(nodes::curvature::make_curvature()); }

}  // namespace matgraph
