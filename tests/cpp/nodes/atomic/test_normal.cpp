// Tests of src/nodes/atomic/normal.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_normal {

using namespace matgraph;
using mgtest::avg;
using mgtest::gray;
using mgtest::Rig;
using mgtest::seal;

TEST_CASE("normal: flat height is (0.5, 0.5, 1), slopes tilt away from the rise, conventions flip green",
          "[nodes][normal]") {
  auto run = [](bool opengl, bool ramp) {
    Rig r;
    if (ramp) {
      Node& n = r.add("h", "perlin_noise");
      n.params["scale"] = ParamValue::integer(1);
    } else {
      gray(r, "h", 0.3);
    }
    Node& nm = r.add("n", "normal");
    nm.params["inversedy"] = ParamValue::boolean(opengl);
    r.g.connect("h", "output", "n", "input1");
    r.g.add_node("o2", "output_roughness");
    r.g.connect("h", "output", "o2", "input");
    seal(r.g);
    Evaluator ev(r.g);
    EvalOptions o;
    o.resolution = 64;
    auto all = ev.evaluate_all(o);
    return std::make_pair(all.at("h:output"), all.at("n:output"));
  };
  auto [h0, flat] = run(false, false);
  CHECK(avg(flat.narrow(1, 0, 1)) == Approx(0.5).margin(1e-6));
  CHECK(avg(flat.narrow(1, 1, 1)) == Approx(0.5).margin(1e-6));
  CHECK(avg(flat.narrow(1, 2, 1)) == Approx(1.0).margin(1e-6));
  auto [h, dx] = run(false, true);
  auto [h2, gl] = run(true, true);
  // Where height rises to the right (du > 0), the normal's x component is below 0.5.
  at::Tensor du = h - at::roll(h, 1, 3);
  at::Tensor nx = dx.narrow(1, 0, 1) - 0.5;
  CHECK((du * nx).sum().item<double>() < 0);
  CHECK(at::allclose(dx.narrow(1, 1, 1) - 0.5, -(gl.narrow(1, 1, 1) - 0.5), 1e-5, 1e-5));
}

TEST_CASE("normal from a known height: a sine ramp gives the analytic slope", "[nodes][normal]") {
  const std::int64_t R = 64;
  const double A = 0.4, intensity = 3.0;
  at::Tensor u = (at::arange(R, at::kDouble) + 0.5) / static_cast<double>(R);
  at::Tensor h = (0.5 + A * at::sin(2 * M_PI * u)).view({1, 1, 1, R}).expand({1, 1, R, R}).contiguous();
  const NodeType& t = Registry::global().at("normal");
  NodeContext c;
  c.type = &t;
  c.node_id = "n";
  c.res = R;
  c.dtype = at::kDouble;
  c.inputs = {h};
  c.output_kinds = {ChannelKind::Color};
  c.continuous["intensity"] = at::full({1, 1}, intensity, at::kDouble);
  c.discrete["inversedy"] = {0};
  c.discrete["input2alpha"] = {0};
  t.kernel(c);
  at::Tensor n = c.outputs.at(0);
  // Backward differences of the sine (exact for the discrete operator), scaled as documented:
  // intensity / 256 per unit of UV slope (Substance's, per DiffMat: intensity x R / 256 per pixel step).
  at::Tensor dhdu = A * (at::sin(2 * M_PI * u) - at::sin(2 * M_PI * (u - 1.0 / R))) * static_cast<double>(R);
  at::Tensor s = -intensity / 256.0 * dhdu;
  at::Tensor nx = s / at::sqrt(s * s + 1.0);
  CHECK(at::allclose(n[0][0][R / 2], nx * 0.5 + 0.5, 1e-9, 1e-9));
  CHECK(at::allclose(n[0][1], at::full({R, R}, 0.5, at::kDouble), 1e-12, 1e-12));  // no slope along v
  CHECK(at::allclose(n[0][2][R / 2], 1.0 / at::sqrt(s * s + 1.0) * 0.5 + 0.5, 1e-9, 1e-9));
  CHECK(at::allclose(n[0][3], at::ones({R, R}, at::kDouble)));  // input2alpha off: alpha 1
  c.discrete["input2alpha"] = {1};                              // on (the default): the height
  t.kernel(c);
  CHECK(at::allclose(c.outputs.at(0)[0][3], h[0][0]));
}

}  // namespace mgtest::nodes_normal
