// Tests of src/nodes/atomic/dirmotionblur.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>
#include <vector>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_dirmotionblur {

using namespace matgraph;
using mgtest::avg;
using mgtest::Rig;

TEST_CASE("dirmotionblur along 0 keeps horizontal stripes and averages vertical ones", "[nodes][dirmotionblur]") {
  for (int res : {128, 256}) {
    INFO("resolution " << res);
    Rig r;
    stripes(r, "h", 8, false);
    stripes(r, "v", 8, true);
    for (const std::string id : {"bh", "bv"}) {
      Node& b = r.add(id, "dirmotionblur");
      b.params["intensity"] = ParamValue::real(16.0);  // segment of 32 px at 256 px = 1/8 of the tile = one period
      b.params["mblurangle"] = ParamValue::real(0.0);
    }
    r.connect("h", "bh", "input1");
    r.connect("v", "bv", "input1");
    auto all = r.all(res);
    CHECK(at::allclose(all.at("bh:output"), all.at("h:output"), 1e-5, 1e-5));
    at::Tensor bv = all.at("bv:output");
    CHECK(bv.std().item<double>() < 1e-4);
    CHECK(avg(bv) == Approx(avg(all.at("v:output"))).margin(1e-5));
  }
  // A quarter turn blurs the vertical stripes not at all; a shorter blur only lowers their contrast.
  Rig r;
  stripes(r, "v", 8, true);
  Node& q = r.add("q", "dirmotionblur");
  q.params["intensity"] = ParamValue::real(16.0);
  q.params["mblurangle"] = ParamValue::real(0.25);
  Node& s = r.add("s", "dirmotionblur");
  s.params["intensity"] = ParamValue::real(4.0);
  r.connect("v", "q", "input1");
  r.connect("v", "s", "input1");
  auto all = r.all(128);
  CHECK(at::allclose(all.at("q:output"), all.at("v:output"), 1e-5, 1e-5));
  const double sd = all.at("s:output").std().item<double>(), sv = all.at("v:output").std().item<double>();
  CHECK(sd < 0.95 * sv);
  CHECK(sd > 0.3 * sv);
}

TEST_CASE("dirmotionblur draws Substance's kernel: coverage-weighted ends, diagonal taps for short lines",
          "[nodes][blur]") {
  // At 256 px. Horizontal, intensity 1.5: (1.5 - 0.5) cos 0 = 1, weights clamp(1 + 1 - |j|) = (1, 1, 1) / 3.
  // An eighth of a turn, intensity 1.2: (1.2 - 0.5) cos 45 = 0.495, a 3 x 3 kernel whose diagonal (tan = 1)
  // weighs (0.495, 1, 0.495) / 1.99, along (-1, -1) .. (1, 1); three eighths: along (-1, 1) .. (1, -1).
  struct Case {
    double intensity, angle;
    std::vector<std::tuple<int, int, double>> taps;  // (dy, dx, weight)
  };
  const double e = 0.7 * std::cos(M_PI / 4.0);
  for (const Case& k :
       {Case{1.5, 0.0, {{0, -1, 1.0 / 3}, {0, 0, 1.0 / 3}, {0, 1, 1.0 / 3}}},
        Case{1.5, 0.25, {{-1, 0, 1.0 / 3}, {0, 0, 1.0 / 3}, {1, 0, 1.0 / 3}}},
        Case{1.2, 0.125, {{-1, -1, e / (1 + 2 * e)}, {0, 0, 1 / (1 + 2 * e)}, {1, 1, e / (1 + 2 * e)}}},
        Case{1.2, 0.375, {{-1, 1, e / (1 + 2 * e)}, {0, 0, 1 / (1 + 2 * e)}, {1, -1, e / (1 + 2 * e)}}}}) {
    INFO("intensity " << k.intensity << ", angle " << k.angle);
    Rig r;
    Node& n = r.add("n", "perlin_noise");
    n.params["scale"] = ParamValue::integer(32);
    Node& d = r.add("d", "dirmotionblur");
    d.params["intensity"] = ParamValue::real(k.intensity);
    d.params["mblurangle"] = ParamValue::real(k.angle);
    r.connect("n", "d", "input1");
    auto all = r.all(256);
    at::Tensor in = all.at("n:output"), want = at::zeros_like(in);
    // out(p) = sum of weight x in(p + (dy, dx)): in rolled by (-dy, -dx).
    for (const auto& [dy, dx, w] : k.taps) want = want + at::roll(in, {-dy, -dx}, {2, 3}) * w;
    CHECK((all.at("d:output") - want).abs().max().item<double>() < 1e-5);
  }
}

}  // namespace mgtest::nodes_dirmotionblur
