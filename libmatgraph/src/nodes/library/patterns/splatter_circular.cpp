// `splatter_circular`: Substance library, patterns.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::splatter_circular {

// --- splatter_circular ------------------------------------------------------------------------------------

NodeType make_splatter_circular() {
  NodeType t;
  t.name = "splatter_circular";
  t.category = "generator";
  t.doc =
      "Shapes placed evenly on a circle around the centre, optionally facing the centre. "
      "Approximation: every Pattern is drawn as a soft ellipse.";
  t.outputs = {def::output(OutputKindRule::Gray, "Shapes in [0,1].")};
  t.params = {def::integer("Number", 8, 1, 256, "Number of shapes on the circle."),
              def::real("Radius", 0.3, 0.0, 1.0, "Radius of the circle (UV)."),
              def::real("Rotation", 0.0, -4.0, 4.0, "Turns the arrangement, in turns."),
              def::integer("Pattern", 0, 0, 64, "Shape of the pattern (drawn as a soft ellipse whatever its value)."),
              def::vec("PatternSize", {0.1, 0.1}, 0.0, 4.0,
                       "Size of each shape (width along the circle, height across), in UV."),
              def::real("pattern_scale", 1.0, 0.0, 10.0, "Multiplies the size of the shapes."),
              def::real("PatternSize_Random", 0.0, 0.0, 1.0, "Random shrinking of each shape."),
              def::real("Position_Random", 0.0, 0.0, 1.0, "Random displacement of each shape (in tenths of the tile)."),
              def::boolean("CenterOrientation", true, "Turn the shapes to face the centre."),
              def::integer("BlendingMode", 0, 0, 3, "0: maximum of the shapes; otherwise they add up (clamped)."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    const std::int64_t N = c.i("Number");
    auto [u, v] = ops::uv_grid(c.res, o);
    at::Tensor r1 = ops::uniform_tensor(c.seed() + 31, {N}, o), r2 = ops::uniform_tensor(c.seed() + 32, {N}, o);
    at::Tensor r3 = ops::uniform_tensor(c.seed() + 33, {N}, o), r4 = ops::uniform_tensor(c.seed() + 34, {N}, o);
    at::Tensor rot = c.f4("Rotation") * (2.0 * M_PI), rad = c.f4("Radius");
    at::Tensor sc = c.f4("pattern_scale") * 0.5, pr = c.f4("Position_Random") * 0.1, sr = c.f4("PatternSize_Random");
    at::Tensor sw = c.f4("PatternSize", 0), sh = c.f4("PatternSize", 1);
    const bool face = c.b("CenterOrientation"), add = c.i("BlendingMode") != 0;
    at::Tensor out;
    for (std::int64_t k = 0; k < N; ++k) {
      at::Tensor th = rot + 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(N);
      at::Tensor cx = 0.5 + rad * at::sin(th) + pr * (r1[k] - 0.5), cy = 0.5 - rad * at::cos(th) + pr * (r2[k] - 0.5);
      at::Tensor dx = ops::wrap(u - cx + 0.5, 1.0) - 0.5, dy = ops::wrap(v - cy + 0.5, 1.0) - 0.5;
      at::Tensor a = face ? th : at::zeros_like(th);
      at::Tensor ca = at::cos(a), sa = at::sin(a);
      at::Tensor along = dx * ca + dy * sa, across = -dx * sa + dy * ca;
      at::Tensor s = sc * (1.0 - sr * r3[k]);
      at::Tensor ex = along / at::clamp(sw * s, 1e-4, 1e9), ey = across / at::clamp(sh * s, 1e-4, 1e9);
      at::Tensor d2 = ex * ex + ey * ey;
      at::Tensor shape = at::clamp(1.0 - d2, 0.0, 1.0);
      shape = shape * shape * (0.8 + 0.2 * r4[k]);
      out = !out.defined() ? shape : (add ? out + shape : at::maximum(out, shape));
    }
    c.outputs = {at::clamp(out, 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

}  // namespace matgraph::nodes::splatter_circular

namespace matgraph {

MATGRAPH_REGISTER_NODES(splatter_circular) {
  registry.add(def::with_test_params(nodes::splatter_circular::make_splatter_circular(),
                                     {{"PatternSize", ParamValue::vec({0.15, 0.1})},
                                      {"PatternSize_Random", ParamValue::real(0.3)},
                                      {"Position_Random", ParamValue::real(0.3)},
                                      {"Rotation", ParamValue::real(0.1)}}));
}

}  // namespace matgraph
