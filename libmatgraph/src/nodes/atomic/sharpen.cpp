// `sharpen`: Substance atomic node.
#include <cmath>

#include "nodes/atomic/alpha_split.hpp"
#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::sharpen {

using namespace nodes::alpha_split;

NodeType make_sharpen() {
  NodeType t;
  t.name = "sharpen";
  t.category = "filter";
  t.doc =
      "Sharpen, as Substance: out = in + intensity x (4 in - its four neighbours), the 3 x 3 Laplacian, at 256 px; "
      "at R px the Laplacian is weighted by (R / 256)^2 so that smooth images sharpen alike at every size. "
      "Wraps; clamped to [0,1]; alpha passes through.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to sharpen.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Sharpened image.")};
  t.params = {def::real("intensity", 1.0, 0.0, 64.0, "Strength of the sharpening (0 leaves the image unchanged).")};
  t.kernel = [](NodeContext& c) {
    auto [rgb, alpha] = split_alpha(c.in(0));
    at::Tensor laplacian = rgb * 4.0 - at::roll(rgb, {1}, {3}) - at::roll(rgb, {-1}, {3}) - at::roll(rgb, {1}, {2}) -
                           at::roll(rgb, {-1}, {2});
    const double scale = std::pow(static_cast<double>(c.res) / 256.0, 2.0);
    c.outputs = {join_alpha(at::clamp(rgb + c.f4("intensity") * scale * laplacian, 0.0, 1.0), alpha)};
  };
  return t;
}

}  // namespace matgraph::nodes::sharpen

namespace matgraph {

MATGRAPH_REGISTER_NODES(sharpen) { registry.add(nodes::sharpen::make_sharpen()); }

}  // namespace matgraph
