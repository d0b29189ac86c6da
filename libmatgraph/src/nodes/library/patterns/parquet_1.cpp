// `parquet_1`: Substance library, patterns.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::parquet_1 {

NodeType make_parquet_1() {
  NodeType t;
  t.name = "parquet_1";
  t.category = "generator";
  t.doc =
      "Basket-weave parquet: square cells of three parallel planks, alternating horizontal and vertical, each plank "
      "its own "
      "brightness, with dark joints. Approximation: Substance's layout is matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Parquet in [0,1].")};
  t.params = {def::real("Luminance_Variation", 0.5, 0.0, 1.0, "Random brightness variation between planks."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    // Drawn at 256 px at least and area-averaged down: the thin joints look the same at every resolution.
    const std::int64_t R = std::max<std::int64_t>(c.res, 256);
    auto [u, v] = ops::uv_grid(R, o);
    const double T = 4.0, P = 3.0;
    at::Tensor a = u * T, b = v * T;
    at::Tensor i = at::floor(a), j = at::floor(b);
    at::Tensor horiz = (ops::wrap(i + j, 2.0) < 1.0);
    at::Tensor fa = a - i, fb = b - j;
    at::Tensor across = at::where(horiz, fb, fa) * P;  // plank coordinate across the planks
    at::Tensor along = at::where(horiz, fa, fb);
    at::Tensor k = at::floor(across);
    at::Tensor id = ((j * T + i) * P + k).to(at::kLong).reshape({-1});
    at::Tensor lum =
        ops::uniform_tensor(c.seed(), {static_cast<std::int64_t>(T * T * P)}, o).index_select(0, id).view({1, 1, R, R});
    at::Tensor fk = across - k;
    auto joint = [](const at::Tensor& f, double w) { return at::clamp(at::minimum(f, 1.0 - f) / w, 0.0, 1.0); };
    at::Tensor j1 = joint(fk, 0.06) * at::minimum(joint(along, 0.02), joint(at::where(horiz, fb, fa), 0.02));
    at::Tensor grain = 0.04 * at::sin(2.0 * M_PI * (fk * 3.0 + 0.3 * at::sin(2.0 * M_PI * along)));
    at::Tensor base = 0.6 + c.f4("Luminance_Variation") * (lum - 0.5) * 0.7 + grain;
    at::Tensor out = at::clamp(base * j1, 0.0, 1.0).expand({c.batch, 1, R, R});
    if (R != c.res) out = at::adaptive_avg_pool2d(out, {c.res, c.res});
    c.outputs = {out.contiguous()};
  };
  return t;
}

}  // namespace matgraph::nodes::parquet_1

namespace matgraph {

MATGRAPH_REGISTER_NODES(parquet_1) { registry.add(nodes::parquet_1::make_parquet_1()); }

}  // namespace matgraph
