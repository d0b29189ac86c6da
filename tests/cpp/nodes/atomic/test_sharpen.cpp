// Tests of src/nodes/atomic/sharpen.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_sharpen {

using namespace matgraph;
using mgtest::avg;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;

TEST_CASE("sharpen keeps constants and raises the contrast of noise", "[nodes][sharpen]") {
  {
    Rig r;
    gray(r, "c", 0.37);
    Node& s = r.add("s", "sharpen");
    s.params["intensity"] = ParamValue::real(3.0);
    r.connect("c", "s", "input1");
    at::Tensor out = r.run("s", 64);
    CHECK(out.min().item<double>() == Approx(0.37).margin(1e-5));
    CHECK(out.max().item<double>() == Approx(0.37).margin(1e-5));
  }
  double previous = 0.0;
  for (double k : {0.0, 0.5, 2.0}) {
    Rig r;
    noise(r, "n", 32);
    Node& s = r.add("s", "sharpen");
    s.params["intensity"] = ParamValue::real(k);
    r.connect("n", "s", "input1");
    auto all = r.all(128);
    at::Tensor in = all.at("n:output"), out = all.at("s:output");
    INFO("intensity " << k);
    if (k == 0.0) CHECK(at::allclose(out, in, 1e-5, 1e-5));
    else CHECK(out.std().item<double>() > previous * 1.01);
    CHECK(avg(out) == Approx(avg(in)).margin(5e-3));
    previous = out.std().item<double>();
  }
}

TEST_CASE("sharpen adds intensity x the 3 x 3 Laplacian at 256 px, weighted by (R / 256)^2 elsewhere",
          "[nodes][sharpen]") {
  for (int res : {256, 128}) {
    INFO("resolution " << res);
    Rig r;
    noise(r, "n", 16);
    Node& s = r.add("s", "sharpen");
    s.params["intensity"] = ParamValue::real(0.8);
    r.connect("n", "s", "input1");
    auto all = r.all(res);
    at::Tensor x = all.at("n:output");
    at::Tensor lap =
        x * 4.0 - at::roll(x, {1}, {3}) - at::roll(x, {-1}, {3}) - at::roll(x, {1}, {2}) - at::roll(x, {-1}, {2});
    const double w = (res / 256.0) * (res / 256.0);
    CHECK((all.at("s:output") - at::clamp(x + 0.8 * w * lap, 0.0, 1.0)).abs().max().item<double>() < 1e-5);
  }
}

}  // namespace mgtest::nodes_sharpen
