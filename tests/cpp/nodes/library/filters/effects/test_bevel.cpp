// Tests of src/nodes/library/filters/effects/bevel.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_bevel {

using namespace matgraph;
using mgtest::avg;
using mgtest::Rig;

TEST_CASE("bevel: a positive distance ramps outwards, a negative one inwards", "[nodes][extras]") {
  auto run = [](double d) {
    Rig r(64);
    Node& s = r.add("s", "polygon_1");
    s.params["Sides"] = ParamValue::integer(4);
    Node& b = r.add("x", "bevel");
    b.params["distance"] = ParamValue::real(d);
    r.g.connect("s", "output", "x", "input");
    return std::make_pair(r.run("s", "output", 128), r.run("x", "height", 128));
  };
  auto [shape, hout] = run(0.1);
  auto [shape2, hin] = run(-0.1);
  at::Tensor inside = shape > 0.5;
  CHECK(hin[0][0][64][64].item<double>() == Approx(1.0).margin(1e-6));  // the centre stays white inwards
  CHECK(avg(hin) < avg(shape));
  CHECK(avg(hout) > avg(shape));
  CHECK(at::masked_select(hout, inside).min().item<double>() == Approx(1.0).margin(1e-6));
  CHECK(hout.max().item<double>() <= 1.0);
}

TEST_CASE("bevel: the ramp's reach is distance x 128 pixels at 256 px; the normal averages two slopes",
          "[nodes][extras]") {
  // A vertical step at 256 px: white on columns 128..255. distance 0.05: a reach of 6.4 px, so the black column
  // 128 - j (j pixels from the nearest white one) is 1 - j / 6.4. distance -0.05: the white column 128 + j is
  // j + 1 pixels from the nearest black one, (j + 1) / 6.4 up to 1.
  Rig r;
  step(r, "step");
  for (double d : {0.05, -0.05}) {
    INFO("distance " << d);
    Node& b = r.add(d > 0 ? "out" : "in", "bevel");
    b.params["distance"] = ParamValue::real(d);
    b.params["normal_intensity"] = ParamValue::real(10.0);
    r.connect("step", d > 0 ? "out" : "in", "input");
  }
  auto all = r.all(256);
  at::Tensor out = all.at("out:height")[0][0], in = all.at("in:height")[0][0];
  for (int j = 0; j <= 8; ++j) {
    INFO("j " << j);
    CHECK(out[7][128 - j].item<double>() == Approx(std::max(0.0, 1.0 - j / 6.4)).margin(1e-5));
    // Inwards: white column 128 + j is j + 1 pixels from the black column 127.
    CHECK(in[7][128 + j].item<double>() == Approx(std::min(1.0, (j + 1) / 6.4)).margin(1e-5));
  }
  // The normal: the mean of the encoded normals of the backward and the forward step, k = 10 per pixel step at
  // 256 px (rows are constant, so only x tilts).
  at::Tensor h = all.at("out:height");
  auto encode = [](const at::Tensor& step) {
    at::Tensor len = at::sqrt(step * step + 1.0);
    return step / len * 0.5 + 0.5;
  };
  const double k = 10.0;
  at::Tensor back = encode((at::roll(h, {1}, {3}) - h) * k), fwd = encode(-(at::roll(h, {-1}, {3}) - h) * k);
  at::Tensor nx = all.at("out:normal").narrow(1, 0, 1);
  CHECK((nx - (back + fwd) * 0.5).abs().max().item<double>() < 1e-5);
}

}  // namespace mgtest::nodes_bevel
