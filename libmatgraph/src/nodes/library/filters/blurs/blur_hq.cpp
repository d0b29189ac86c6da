// `blur_hq_grayscale`, `blur_hq`: Substance library, filters / blurs.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/library/filters/blurs/blur_hq_passes.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::blur_hq {

using namespace nodes::blur_hq_passes;

NodeType make_blur_hq(bool color) {
  NodeType t;
  t.name = color ? "blur_hq" : "blur_hq_grayscale";
  t.category = "filter";
  t.doc =
      "Substance's Blur HQ: four directional box blurs one after the other (0, 1/8, 1/4 and 7/8 of a turn), each "
      "over a segment of half-length 0.66 x Intensity pixels at 256 px; high Quality averages them with four more "
      "at the sixteenths between. Wraps around.";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to blur.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Blurred image.")};
  t.params = {def::real("Intensity", 10.0, 0.0, 128.0, "Blur reach in pixels at 256 px."),
              def::choice("Quality", {"low", "high"}, 0, "high: eight directions instead of four, rounder.")};
  t.kernel = [](NodeContext& c) { c.outputs = {blur_hq_filter(c.in(0), c.f4("Intensity"), c.i("Quality") == 1)}; };
  return t;
}

NodeType make_blur_hq_gray() { return make_blur_hq(false); }

NodeType make_blur_hq_color() { return make_blur_hq(true); }

}  // namespace matgraph::nodes::blur_hq

namespace matgraph {

MATGRAPH_REGISTER_NODES(blur_hq) {
  registry.add(nodes::blur_hq::make_blur_hq_gray());
  registry.add(nodes::blur_hq::make_blur_hq_color());
}

}  // namespace matgraph
