// Tests of src/nodes/atomic/emboss.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_emboss {

using namespace matgraph;
using mgtest::color;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;

TEST_CASE("emboss: a flat height changes nothing, slopes facing the light brighten", "[nodes][emboss]") {
  {
    Rig r;
    color(r, "c", {0.4, 0.5, 0.6, 0.8});
    gray(r, "h", 0.3);
    Node& e = r.add("e", "emboss");
    r.connect("c", "e", "input1");
    r.connect("h", "e", "inputgradient");
    at::Tensor out = r.run("e", 64);
    REQUIRE(out.size(1) == 4);
    const double expected[] = {0.4, 0.5, 0.6, 0.8};
    for (int ch = 0; ch < 4; ++ch) {
      CHECK(out.narrow(1, ch, 1).min().item<double>() == Approx(expected[ch]).margin(1e-6));
      CHECK(out.narrow(1, ch, 1).max().item<double>() == Approx(expected[ch]).margin(1e-6));
    }
  }
  // Light along +u on grey: out = 0.5 + intensity / 256 x dh/du (white highlight, black shadow), the slope by
  // backward differences, (h[x] - h[x - 1]) R.
  Rig r;
  gray(r, "g", 0.5);
  noise(r, "h", 2);
  Node& e = r.add("e", "emboss");
  e.params["intensity"] = ParamValue::real(8.0);
  r.connect("g", "e", "input1");
  r.connect("h", "e", "inputgradient");
  auto all = r.all(64);
  at::Tensor h = all.at("h:output"), out = all.at("e:output");
  at::Tensor du = (h - at::roll(h, 1, 3)) * 64.0;
  CHECK(at::allclose(out, at::clamp(0.5 + 8.0 / 256.0 * du, 0.0, 1.0), 1e-5, 1e-5));
  CHECK((out - 0.5).abs().max().item<double>() > 0.02);
}

}  // namespace mgtest::nodes_emboss
