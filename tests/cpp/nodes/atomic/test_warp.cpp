// Tests of src/nodes/atomic/warp.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_warp {

using namespace matgraph;
using mgtest::Rig;

TEST_CASE("warp reads the slope by backward differences, in UV units", "[nodes][warp]") {
  // The gradient input is a vertical step of height h at column 32 (of 64): m[x] - m[x - 1] is h at column 32
  // and -h at column 0 (the wrap), 0 elsewhere; a central difference would spread it over columns 31 and 32.
  // The slope in UV is h R there, so the sampling moves by intensity / 256 x h R along u.
  const int res = 64;
  const double h = 0.25, intensity = 2.0;
  Rig r;
  stripes(r, "ramp", 1, true);
  step(r, "g", h);
  Node& w = r.add("w", "warp");
  w.params["intensity"] = ParamValue::real(intensity);
  r.connect("ramp", "w", "input1");
  r.connect("g", "w", "inputgradient");
  at::Tensor out = r.run("w", "output", res)[0][0], in = r.run("ramp", "output", res)[0][0];
  const double shift = intensity / 256.0 * h * res;  // UV: 0.125, eight pixels
  for (int x = 0; x < res; ++x) {
    INFO("column " << x);
    double expect = in[5][x].item<double>();
    if (x == 32) expect = in[5][x + 8].item<double>();   // sampled 8 px to the right
    if (x == 0) expect = in[5][res - 8].item<double>();  // 8 px to the left, across the wrap
    CHECK(out.select(1, x).min().item<double>() == Approx(expect).margin(1e-4));
    CHECK(out.select(1, x).max().item<double>() == Approx(expect).margin(1e-4));
  }
  CHECK(shift == Approx(0.125));
}

}  // namespace mgtest::nodes_warp
