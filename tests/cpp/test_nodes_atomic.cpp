// Behaviour of the Substance atomic nodes (directionalwarp, sharpen, dirmotionblur, distance,
// dyngradient, emboss, curve, shuffle, fxmaps) and the library switches: real values, not shapes.
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using namespace matgraph;
using mgtest::avg;
using mgtest::color;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;
using mgtest::seal;

namespace {

// A sawtooth ramp repeated `tiling` times: across the columns (vertical stripes) or down the rows.
Node& stripes(Rig& r, const std::string& id, int tiling, bool vertical_stripes) {
  Node& n = r.add(id, "gradient_linear_1");
  n.params["Tiling"] = ParamValue::integer(tiling);
  n.params["rotation"] = ParamValue::integer(vertical_stripes ? 0 : 1);
  return n;
}

double val(const at::Tensor& t, int c, int y, int x) { return t[0][c][y][x].item<double>(); }
// Mean absolute difference between horizontal neighbours: a roughness measure.
double roughness(const at::Tensor& t) { return (t - at::roll(t, 1, 3)).abs().mean().item<double>(); }

}  // namespace

TEST_CASE("directionalwarp along angle 0 by a constant intensity is a horizontal shift", "[nodes][directionalwarp]") {
  for (int res : {64, 128}) {
    INFO("resolution " << res);
    Rig r;
    stripes(r, "s", 4, true);
    gray(r, "one", 1.0);
    Node& w = r.add("w", "directionalwarp");
    w.params["intensity"] = ParamValue::real(16.0);  // 16 px at 256 px = 1/16 of the tile
    w.params["warpangle"] = ParamValue::real(0.0);
    r.connect("s", "w", "input1");
    r.connect("one", "w", "inputintensity");
    auto all = r.all(res);
    at::Tensor in = all.at("s:output"), out = all.at("w:output");
    // out(x) = in(x + 1/16): the content moves left by res/16 pixels.
    CHECK(at::allclose(out, at::roll(in, -res / 16, 3), 1e-5, 1e-5));
  }
  // Angle 0.25 moves along v, and the intensity input scales the shift (0.5 halves it).
  Rig r;
  stripes(r, "s", 4, false);
  gray(r, "half", 0.5);
  Node& w = r.add("w", "directionalwarp");
  w.params["intensity"] = ParamValue::real(32.0);
  w.params["warpangle"] = ParamValue::real(0.25);
  r.connect("s", "w", "input1");
  r.connect("half", "w", "inputintensity");
  auto all = r.all(64);
  CHECK(at::allclose(all.at("w:output"), at::roll(all.at("s:output"), -4, 2), 1e-5, 1e-5));
}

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

namespace {

// A 2 x 2 pixel dot (at 128 px) centred on the tile, as a mask.
void dot(Rig& r, const std::string& id, double offset = 0.0) {
  Node& t = r.add(id + "_tile", "tile_generator");
  t.params["Nb_X"] = ParamValue::integer(1);
  t.params["Nb_Y"] = ParamValue::integer(1);
  t.params["Pattern_Type"] = ParamValue::choice(1);  // square
  t.params["Interstice"] = ParamValue::vec({0.98, 0.0, 0.98, 0.0});
  Node& m = r.add(id, "transformation");
  m.params["offset"] = ParamValue::vec({offset, offset});
  r.connect(id + "_tile", id, "input1");
}

}  // namespace

TEST_CASE("distance: a single dot gives a radial linear falloff of the right radius", "[nodes][distance]") {
  const int res = 128;
  for (double dist : {16.0, 40.0}) {
    INFO("distance " << dist);
    Rig r;
    dot(r, "m");
    Node& d = r.add("d", "distance");
    d.params["distance"] = ParamValue::real(dist);
    r.connect("m", "d", "mask");
    auto all = r.all(res);
    at::Tensor mask = all.at("m:output"), f = all.at("d:output");
    REQUIRE(f.size(1) == 1);
    // The dot is pixels 63 and 64 of rows 63 and 64.
    CHECK(val(mask, 0, 63, 63) > 0.5);
    CHECK(val(mask, 0, 64, 64) > 0.5);
    CHECK(val(mask, 0, 64, 65) < 0.5);
    CHECK(val(f, 0, 64, 64) == Approx(1.0));
    const double reach = dist / 256.0 * res;  // in pixels at this resolution
    // Along the row, pixel 64 + j is j pixels from the dot's last pixel, j - 0.5 from its edge.
    int last = 0;
    for (int j = 1; j < 60; ++j) {
      const double fj = val(f, 0, 64, 64 + j);
      CHECK(fj == Approx(std::clamp(1.0 - (j - 0.5) / reach, 0.0, 1.0)).margin(1e-5));
      if (fj > 0) last = j;
      // Radial: the same down the column, and to the left.
      CHECK(val(f, 0, 64 + j, 64) == Approx(fj).margin(1e-6));
      CHECK(val(f, 0, 63, 63 - j) == Approx(fj).margin(1e-6));
    }
    // The falloff ends within a pixel of `distance` beyond the dot's edge.
    CHECK(std::abs((last + 0.5) - reach) <= 1.0);
    // Diagonally the distance is Euclidean.
    for (int j : {3, 5})
      CHECK(val(f, 0, 64 + j, 64 + j) ==
            Approx(std::clamp(1.0 - (j * std::sqrt(2.0) - 0.5) / reach, 0.0, 1.0)).margin(1e-5));
  }
}

TEST_CASE("distance wraps around the tile and spreads the source", "[nodes][distance]") {
  const int res = 128;
  // The dot moved to the corner: its falloff continues across the borders.
  Rig r;
  dot(r, "m", 0.5);
  Node& d = r.add("d", "distance");
  d.params["distance"] = ParamValue::real(24.0);
  r.connect("m", "d", "mask");
  gray(r, "src", 0.7);
  Node& s = r.add("s", "distance");
  s.params["distance"] = ParamValue::real(24.0);
  r.connect("m", "s", "mask");
  r.connect("src", "s", "source");
  auto all = r.all(res);
  at::Tensor f = all.at("d:output");
  CHECK(val(all.at("m:output"), 0, 0, 0) > 0.5);
  CHECK(val(all.at("m:output"), 0, 127, 127) > 0.5);
  for (int j = 1; j < 16; ++j) {
    CHECK(val(f, 0, 0, j) == Approx(val(f, 0, 0, 127 - j)).margin(1e-6));
    CHECK(val(f, 0, j, 0) == Approx(val(f, 0, 127 - j, 0)).margin(1e-6));
  }
  CHECK(val(f, 0, 0, 5) > 0.0);
  // combinedistance: the spread source times the falloff.
  CHECK(at::allclose(all.at("s:output"), f * 0.7, 1e-5, 1e-5));
}

TEST_CASE("distance with a source: every pixel takes the source at its nearest shape", "[nodes][distance]") {
  // Two vertical lines (the last column of each of two ramps) as shapes; the source is a horizontal ramp.
  Rig r;
  stripes(r, "lines_ramp", 2, true);
  Node& lv = r.add("lines", "levels");  // keeps only the top of each ramp
  lv.params["levelinlow"] = ParamValue::vec({0.97, 0, 0, 0});
  lv.params["levelinhigh"] = ParamValue::vec({0.98, 1, 1, 1});
  r.connect("lines_ramp", "lines", "input1");
  stripes(r, "ramp", 1, true);
  Node& d = r.add("d", "distance");
  d.params["distance"] = ParamValue::real(256.0);
  d.params["combinedistance"] = ParamValue::boolean(false);
  r.connect("lines", "d", "mask");
  r.connect("ramp", "d", "source");
  auto all = r.all(64);
  at::Tensor mask = all.at("lines:output"), ramp = all.at("ramp:output"), out = all.at("d:output");
  std::vector<int> sites;
  for (int x = 0; x < 64; ++x)
    if (val(mask, 0, 10, x) > 0.5) sites.push_back(x);
  REQUIRE(sites.size() == 2);
  for (int x = 0; x < 64; ++x) {
    // The nearest line, measured around the tile.
    auto gap = [&](int s) {
      int g = std::abs(x - s);
      return std::min(g, 64 - g);
    };
    const int near = gap(sites[0]) <= gap(sites[1]) ? sites[0] : sites[1];
    if (gap(sites[0]) == gap(sites[1])) continue;  // a tie: either is right
    INFO("column " << x);
    CHECK(val(out, 0, 10, x) == Approx(val(ramp, 0, 10, near)).margin(1e-6));
  }
}

TEST_CASE("dyngradient with a ramp as the gradient maps values to themselves", "[nodes][dyngradient]") {
  for (int vertical : {0, 1}) {
    INFO("uvselector " << vertical);
    Rig r;
    noise(r, "n", 4);
    stripes(r, "ramp", 1, vertical == 0);  // horizontal ramp for horizontal, vertical ramp for vertical
    Node& g = r.add("g", "dyngradient");
    g.params["uvselector"] = ParamValue::choice(vertical);
    g.params["coordinate"] = ParamValue::real(0.6);
    r.connect("n", "g", "input1");
    r.connect("ramp", "g", "input2");
    auto all = r.all(64);
    CHECK(at::allclose(all.at("g:output"), all.at("n:output"), 1e-4, 1e-4));
  }
  // The coordinate picks the row: a vertical ramp read along a row is the constant at that row.
  Rig r;
  noise(r, "n", 4);
  stripes(r, "ramp", 1, false);
  Node& g = r.add("g", "dyngradient");
  g.params["coordinate"] = ParamValue::real(0.25);
  r.connect("n", "g", "input1");
  r.connect("ramp", "g", "input2");
  at::Tensor out = r.run("g", 64);
  CHECK(out.min().item<double>() == Approx(0.25).margin(1e-4));
  CHECK(out.max().item<double>() == Approx(0.25).margin(1e-4));
}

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
  // Light along +u on grey: out = 0.5 + intensity / 256 x dh/du (white highlight, black shadow).
  Rig r;
  gray(r, "g", 0.5);
  noise(r, "h", 2);
  Node& e = r.add("e", "emboss");
  e.params["intensity"] = ParamValue::real(8.0);
  r.connect("g", "e", "input1");
  r.connect("h", "e", "inputgradient");
  auto all = r.all(64);
  at::Tensor h = all.at("h:output"), out = all.at("e:output");
  at::Tensor du = (at::roll(h, -1, 3) - at::roll(h, 1, 3)) * (64.0 / 2.0);
  CHECK(at::allclose(out, at::clamp(0.5 + 8.0 / 256.0 * du, 0.0, 1.0), 1e-5, 1e-5));
  CHECK((out - 0.5).abs().max().item<double>() > 0.02);
}

TEST_CASE("curve: the identity, and a three-point curve by hand", "[nodes][curve]") {
  {
    Rig r;
    noise(r, "n", 4);
    r.add("c", "curve");
    r.connect("n", "c", "input1");
    auto all = r.all(32);
    CHECK(at::allclose(all.at("c:output"), all.at("n:output"), 1e-5, 1e-5));
  }
  // Points (0, 0), (0.5, 0.8), (1, 1), given out of order.
  // Linear: 0.25 -> 0.4, 0.75 -> 0.9. Smooth (PCHIP): secants 1.6 and 0.4, tangents 1.6, 0.64, 0.4;
  // the Hermite cubic at the segment midpoints gives 0.46 and 0.915.
  struct Case {
    double x;
    double linear, smooth;
  };
  for (Case k :
       {Case{0.25, 0.4, 0.46}, Case{0.75, 0.9, 0.915}, Case{0.5, 0.8, 0.8}, Case{0.0, 0.0, 0.0}, Case{1.0, 1.0, 1.0}}) {
    for (int mode : {0, 1}) {
      INFO("x " << k.x << " interpolation " << mode);
      Rig r;
      gray(r, "i", k.x);
      Node& c = r.add("c", "curve");
      c.params["curveluminance"] = ParamValue::array({0.5, 0.8, 1.0, 1.0, 0.0, 0.0});
      c.params["interpolation"] = ParamValue::choice(mode);
      r.connect("i", "c", "input1");
      CHECK(avg(r.run("c")) == Approx(mode == 0 ? k.linear : k.smooth).margin(1e-5));
    }
  }
  // Colour: R, G and B through the curve, alpha kept; beyond the points the curve is constant.
  Rig r;
  color(r, "col", {0.25, 0.75, 0.1, 0.3});
  Node& c = r.add("c", "curve");
  c.params["curveluminance"] = ParamValue::array({0.2, 0.3, 0.8, 0.6});
  c.params["interpolation"] = ParamValue::choice(0);
  r.connect("col", "c", "input1");
  at::Tensor out = r.run("c").mean({0, 2, 3});
  CHECK(out[0].item<double>() == Approx(0.3 + 0.3 * 0.05 / 0.6).margin(1e-5));
  CHECK(out[1].item<double>() == Approx(0.3 + 0.3 * 0.55 / 0.6).margin(1e-5));
  CHECK(out[2].item<double>() == Approx(0.3).margin(1e-5));
  CHECK(out[3].item<double>() == Approx(0.3).margin(1e-5));
}

TEST_CASE("shuffle copies the chosen channels of both inputs", "[nodes][shuffle]") {
  auto run = [](std::vector<int> ch, bool second) {
    Rig r;
    color(r, "a", {0.1, 0.2, 0.3, 0.4});
    color(r, "b", {0.5, 0.6, 0.7, 0.8});
    Node& s = r.add("s", "shuffle");
    const char* names[] = {"channelred", "channelgreen", "channelblue", "channelalpha"};
    for (int i = 0; i < 4; ++i) s.params[names[i]] = ParamValue::choice(ch[i]);
    r.connect("a", "s", "input1");
    if (second) r.connect("b", "s", "input2");
    return r.run("s").mean({0, 2, 3});
  };
  auto expect = [](const at::Tensor& t, std::vector<double> v) {
    for (int i = 0; i < 4; ++i) CHECK(t[i].item<double>() == Approx(v[i]).margin(1e-6));
  };
  expect(run({0, 1, 2, 3}, true), {0.1, 0.2, 0.3, 0.4});
  expect(run({2, 4, 0, 7}, true), {0.3, 0.5, 0.1, 0.8});
  expect(run({3, 3, 6, 5}, true), {0.4, 0.4, 0.7, 0.6});
  expect(run({4, 5, 6, 7}, false), {0.1, 0.2, 0.3, 0.4});  // no input2: input1's own channels
  // A grayscale input is promoted: grey in R, G, B and alpha 1.
  Rig r;
  gray(r, "g", 0.35);
  Node& s = r.add("s", "shuffle");
  s.params["channelred"] = ParamValue::choice(3);
  s.params["channelalpha"] = ParamValue::choice(0);
  r.connect("g", "s", "input1");
  expect(r.run("s").mean({0, 2, 3}), {1.0, 0.35, 0.35, 0.35});
}

TEST_CASE("switch and switch_grayscale pick input_1 when true, input_2 when false", "[nodes][switch]") {
  for (bool flag : {true, false}) {
    Rig r;
    gray(r, "a", 0.2);
    gray(r, "b", 0.7);
    color(r, "ca", {0.1, 0.2, 0.3, 1.0});
    color(r, "cb", {0.9, 0.8, 0.7, 0.6});
    Node& s = r.add("s", "switch_grayscale");
    s.params["switch"] = ParamValue::boolean(flag);
    r.connect("a", "s", "input_1");
    r.connect("b", "s", "input_2");
    Node& c = r.add("c", "switch");
    c.params["switch"] = ParamValue::boolean(flag);
    r.connect("ca", "c", "input_1");
    r.connect("cb", "c", "input_2");
    auto all = r.all();
    CHECK(at::equal(all.at("s:output"), all.at(flag ? "a:output" : "b:output")));
    at::Tensor out = all.at("c:output");
    REQUIRE(out.size(1) == 4);
    CHECK(at::equal(out, all.at(flag ? "ca:output" : "cb:output")));
  }
}

TEST_CASE("multi_switch picks input k, clamped to the number of inputs", "[nodes][switch]") {
  for (const std::string type : {"multi_switch_grayscale", "multi_switch"}) {
    for (int k : {1, 3, 5, 9}) {
      INFO(type << " selection " << k);
      Rig r;
      Node& s = r.add("s", type);
      s.params["input_number"] = ParamValue::integer(5);
      s.params["input_selection"] = ParamValue::integer(k);
      for (int i = 1; i <= 5; ++i) {
        gray(r, "in" + std::to_string(i), 0.1 * i);
        r.connect("in" + std::to_string(i), "s", "input_" + std::to_string(i));
      }
      at::Tensor out = r.run("s");
      CHECK(out.size(1) == (type == "multi_switch" ? 4 : 1));
      CHECK(avg(out.narrow(1, 0, 1)) == Approx(0.1 * std::min(k, 5)).margin(1e-6));
    }
  }
  // An unconnected choice is black.
  Rig r;
  Node& s = r.add("s", "multi_switch_grayscale");
  s.params["input_number"] = ParamValue::integer(3);
  s.params["input_selection"] = ParamValue::integer(3);
  gray(r, "a", 0.5);
  r.connect("a", "s", "input_1");
  CHECK(r.run("s").abs().max().item<double>() == 0.0);
}

TEST_CASE("fxmaps: the seed changes the pattern but not its statistics, hurst sets the roughness", "[nodes][fxmaps]") {
  auto run = [](int seed, double hurst, bool colour) {
    Rig r;
    Node& n = r.add("f", "fxmaps");
    n.params["randomseed"] = ParamValue::integer(seed);
    n.params["hurst"] = ParamValue::real(hurst);
    n.params["colorswitch"] = ParamValue::boolean(colour);
    return r.run("f", 128);
  };
  at::Tensor a = run(1, 0.7, false), b = run(2, 0.7, false);
  REQUIRE(a.size(1) == 1);
  CHECK(a.min().item<double>() >= 0.0);
  CHECK(a.max().item<double>() <= 1.0);
  CHECK(a.std().item<double>() > 0.05);
  CHECK((a - b).abs().mean().item<double>() > 0.02);
  CHECK(avg(a) == Approx(avg(b)).margin(0.1));
  CHECK(a.std().item<double>() == Approx(b.std().item<double>()).epsilon(0.35));
  double previous = 0.0;
  for (double h : {0.2, 0.5, 0.8, 1.0}) {
    INFO("hurst " << h);
    const double rough = roughness(run(3, h, false));
    CHECK(rough > previous * 1.1);
    previous = rough;
  }
  at::Tensor c = run(1, 0.7, true);
  REQUIRE(c.size(1) == 4);
  CHECK(avg(c.narrow(1, 3, 1)) == Approx(1.0));
  CHECK((c.narrow(1, 0, 1) - c.narrow(1, 1, 1)).abs().mean().item<double>() > 0.02);  // independent channels
  // opacitymult scales the noise; renderroi clips it.
  Rig r;
  Node& n = r.add("f", "fxmaps");
  n.params["colorswitch"] = ParamValue::boolean(false);
  n.params["opacitymult"] = ParamValue::real(0.5);
  n.params["renderroi"] = ParamValue::vec({0.25, 0.75, 0.0, 0.5});
  Node& full = r.add("g", "fxmaps");
  full.params["colorswitch"] = ParamValue::boolean(false);
  auto all = r.all(64);
  at::Tensor clipped = all.at("f:output"), whole = all.at("g:output");
  CHECK(at::allclose(clipped.narrow(2, 0, 32).narrow(3, 16, 32), whole.narrow(2, 0, 32).narrow(3, 16, 32) * 0.5, 1e-5,
                     1e-5));
  CHECK(clipped.narrow(2, 32, 32).abs().max().item<double>() == 0.0);
  CHECK(clipped.narrow(3, 0, 16).abs().max().item<double>() == 0.0);
}

TEST_CASE("the atomic nodes evaluate batches of parameter sets like one set at a time", "[nodes][batch]") {
  for (const std::string type :
       {"directionalwarp", "dirmotionblur", "sharpen", "emboss", "distance", "curve", "dyngradient", "fxmaps"}) {
    INFO(type);
    Graph g = mgtest::harness(type);
    ParameterSet base = parameters_of(g, true);
    ParameterSet batch;
    for (const auto& [k, v] : base.values) {
      if (k.rfind("x/", 0) != 0) continue;
      batch.values[k] = at::cat({v, v * 0.9}, 0);
    }
    REQUIRE_FALSE(batch.values.empty());
    Evaluator ev(g);
    EvalOptions o;
    o.resolution = 32;
    Maps together = ev.evaluate(o, batch);
    for (std::int64_t b = 0; b < 2; ++b) {
      ParameterSet one;
      for (const auto& [k, v] : batch.values) one.values[k] = v.narrow(0, b, 1);
      Maps single = ev.evaluate(o, one);
      for (const auto& u : Maps::usages()) {
        if (!single.get(u).defined()) continue;
        INFO("item " << b << " map " << u);
        CHECK(at::allclose(together.get(u).narrow(0, b, 1), single.get(u), 1e-5, 1e-5));
      }
    }
    // And the two items differ.
    at::Tensor first = together.get(together.basecolor.defined() ? "basecolor" : "roughness");
    CHECK_FALSE(at::allclose(first.narrow(0, 0, 1), first.narrow(0, 1, 1), 1e-6, 1e-6));
  }
}
