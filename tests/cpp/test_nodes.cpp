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

namespace {}  // namespace

TEST_CASE("blend modes follow their formulas", "[nodes][blend]") {
  const double s = 0.7, d = 0.4, op = 0.6, mask = 0.5;
  auto expected = [&](const std::string& mode) {
    double f = 0;
    if (mode == "copy" || mode == "switch") f = s;
    else if (mode == "add") f = d + s;
    else if (mode == "subtract") f = d - s;
    else if (mode == "multiply") f = d * s;
    else if (mode == "add_sub") f = d + 2 * s - 1;
    else if (mode == "max") f = std::max(s, d);
    else if (mode == "min") f = std::min(s, d);
    else if (mode == "divide") f = d / s;
    else if (mode == "overlay") f = d < 0.5 ? 2 * d * s : 1 - 2 * (1 - d) * (1 - s);
    else if (mode == "screen") f = 1 - (1 - d) * (1 - s);
    else if (mode == "soft_light") f = (1 - 2 * s) * d * d + 2 * s * d;
    return std::clamp(d + (f - d) * op * mask, 0.0, 1.0);
  };
  const auto& modes = Registry::global().at("blend").find_param("blendingmode")->choices;
  REQUIRE(modes.size() == 12);
  for (std::size_t m = 0; m < modes.size(); ++m) {
    INFO(modes[m]);
    Rig r;
    gray(r, "s", s);
    gray(r, "d", d);
    gray(r, "m", mask);
    Node& b = r.add("b", "blend");
    b.params["blendingmode"] = ParamValue::choice(static_cast<int>(m));
    b.params["opacitymult"] = ParamValue::real(op);
    r.g.connect("s", "output", "b", "source");
    r.g.connect("d", "output", "b", "destination");
    r.g.connect("m", "output", "b", "opacity");
    at::Tensor out = r.run("b");
    CHECK(out.size(1) == 1);
    CHECK(avg(out) == Approx(expected(modes[m])).margin(1e-5));
  }
}

TEST_CASE("blend of colour over grey promotes to colour and composites alpha", "[nodes][blend]") {
  Rig r;
  Node& c = r.add("c", "uniform");
  c.params["outputcolor"] = ParamValue::vec({1.0, 0.0, 0.0, 0.5});
  gray(r, "d", 0.2);
  r.add("b", "blend");
  r.g.connect("c", "output", "b", "source");
  r.g.connect("d", "output", "b", "destination");
  at::Tensor out = r.run("b");
  REQUIRE(out.size(1) == 4);
  // Copy with alpha blending: rgb = lerp(0.2, src, 0.5), alpha = 1 over 1.
  CHECK(avg(out.narrow(1, 0, 1)) == Approx(0.6).margin(1e-5));
  CHECK(avg(out.narrow(1, 1, 1)) == Approx(0.1).margin(1e-5));
  CHECK(avg(out.narrow(1, 3, 1)) == Approx(1.0).margin(1e-5));
}

TEST_CASE("levels maps black, mid and white points", "[nodes][levels]") {
  for (double x : {0.1, 0.3, 0.5, 0.8}) {
    Rig r;
    gray(r, "i", x);
    Node& l = r.add("l", "levels");
    l.params["levelinlow"] = ParamValue::vec({0.2, 0, 0, 0});
    l.params["levelinhigh"] = ParamValue::vec({0.7, 1, 1, 1});
    l.params["levelinmid"] = ParamValue::vec({0.3, 0.5, 0.5, 0.5});
    l.params["leveloutlow"] = ParamValue::vec({0.1, 0, 0, 0});
    l.params["levelouthigh"] = ParamValue::vec({0.9, 1, 1, 1});
    r.g.connect("i", "output", "l", "input1");
    double t = std::clamp((x - 0.2) / 0.5, 0.0, 1.0);
    double gamma = std::log(0.5) / std::log(0.3);
    CHECK(avg(r.run("l")) == Approx(0.1 + 0.8 * std::pow(t, gamma)).margin(1e-4));
  }
}

TEST_CASE("hsl at 0.5 is the identity and hue turns colours", "[nodes][hsl]") {
  auto run = [](double hue, double sat, double lum) {
    Rig r;
    Node& c = r.add("c", "uniform");
    c.params["outputcolor"] = ParamValue::vec({0.8, 0.3, 0.2, 1.0});
    Node& h = r.add("h", "hsl");
    h.params["hue"] = ParamValue::real(hue);
    h.params["saturation"] = ParamValue::real(sat);
    h.params["luminosity"] = ParamValue::real(lum);
    r.g.connect("c", "output", "h", "input1");
    return r.run("h").mean({0, 2, 3});
  };
  at::Tensor id = run(0.5, 0.5, 0.5);
  CHECK(id[0].item<double>() == Approx(0.8).margin(1e-5));
  CHECK(id[1].item<double>() == Approx(0.3).margin(1e-5));
  CHECK(id[2].item<double>() == Approx(0.2).margin(1e-5));
  at::Tensor turned = run(0.5 + 1.0 / 6.0, 0.5, 0.5);  // +120 degrees: red -> green dominant
  CHECK(turned[1].item<double>() > turned[0].item<double>());
  for (double full : {0.0, 1.0}) {  // a whole turn either way is the identity
    at::Tensor same = run(full, 0.5, 0.5);
    CHECK(same[0].item<double>() == Approx(0.8).margin(1e-4));
    CHECK(same[1].item<double>() == Approx(0.3).margin(1e-4));
  }
  at::Tensor half = run(0.25, 0.5, 0.5);  // half a turn: red -> cyan
  CHECK(half[2].item<double>() > half[0].item<double>());
  at::Tensor grey = run(0.5, 0.0, 0.5);  // saturation removed
  CHECK(grey[0].item<double>() == Approx(grey[1].item<double>()).margin(1e-5));
  CHECK(run(0.5, 0.5, 0.8)[0].item<double>() > 0.8);
}

TEST_CASE("gradient map interpolates between sorted keys", "[nodes][gradient]") {
  for (double x : {0.0, 0.25, 0.6, 1.0}) {
    Rig r;
    gray(r, "i", x);
    Node& m = r.add("m", "gradient");
    // Deliberately unsorted keys.
    m.params["gradientrgba"] = ParamValue::array({1.0, 1, 0, 0, 1, 0.0, 0, 0, 1, 1, 0.5, 0, 1, 0, 1});
    r.g.connect("i", "output", "m", "input1");
    at::Tensor out = r.run("m").mean({0, 2, 3});
    double red = x <= 0.5 ? 0.0 : (x - 0.5) / 0.5, green = x <= 0.5 ? x / 0.5 : 1 - (x - 0.5) / 0.5,
           blue = x <= 0.5 ? 1 - x / 0.5 : 0;
    CHECK(out[0].item<double>() == Approx(red).margin(1e-5));
    CHECK(out[1].item<double>() == Approx(green).margin(1e-5));
    CHECK(out[2].item<double>() == Approx(blue).margin(1e-5));
  }
}

TEST_CASE("transformation: identity, integer tiling and offset", "[nodes][transformation]") {
  auto run = [](std::vector<double> m, std::vector<double> off) {
    Rig r;
    Node& n = r.add("n", "perlin_noise");
    n.params["scale"] = ParamValue::integer(4);
    Node& t = r.add("t", "transformation");
    t.params["matrix22"] = ParamValue::vec(m);
    t.params["offset"] = ParamValue::vec(off);
    r.g.connect("n", "output", "t", "input1");
    r.g.add_node("o2", "output_roughness");
    r.g.connect("n", "output", "o2", "input");
    seal(r.g);
    Evaluator ev(r.g);
    EvalOptions o;
    o.resolution = 64;
    auto all = ev.evaluate_all(o);
    return std::make_pair(all.at("n:output"), all.at("t:output"));
  };
  auto [src, same] = run({1, 0, 0, 1}, {0, 0});
  CHECK(at::allclose(src, same, 1e-5, 1e-5));
  auto [src2, twice] = run({2, 0, 0, 2}, {0, 0});
  // Repeated twice: the left half equals the right half.
  CHECK(at::allclose(twice.narrow(3, 0, 32), twice.narrow(3, 32, 32), 1e-5, 1e-5));
  auto [src3, moved] = run({1, 0, 0, 1}, {0.25, 0});
  CHECK(at::allclose(moved, at::roll(src3, 16, 3), 1e-5, 1e-5));
}

TEST_CASE("blur keeps the mean, lowers the variance, and more blur lowers it more", "[nodes][blur]") {
  auto run = [](double intensity) {
    Rig r;
    Node& n = r.add("n", "perlin_noise");
    n.params["scale"] = ParamValue::integer(16);
    Node& b = r.add("b", "blur");
    b.params["intensity"] = ParamValue::real(intensity);
    r.g.connect("n", "output", "b", "input1");
    return r.run("b", "output", 128);
  };
  at::Tensor none = run(0), some = run(4), lots = run(20);
  CHECK(avg(some) == Approx(avg(none)).margin(1e-5));
  CHECK(some.std().item<double>() < none.std().item<double>());
  CHECK(lots.std().item<double>() < some.std().item<double>());
}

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
  at::Tensor du = at::roll(h, -1, 3) - at::roll(h, 1, 3);
  at::Tensor nx = dx.narrow(1, 0, 1) - 0.5;
  CHECK((du * nx).sum().item<double>() < 0);
  CHECK(at::allclose(dx.narrow(1, 1, 1) - 0.5, -(gl.narrow(1, 1, 1) - 0.5), 1e-5, 1e-5));
}

TEST_CASE("generators: value ranges, seeds change the pattern but not its statistics", "[nodes][generators]") {
  for (const std::string type : {"perlin_noise", "fractal_sum_base", "voronoi", "tile_generator"}) {
    INFO(type);
    auto run = [&](int seed) {
      Rig r;
      Node& n = r.add("n", type);
      n.params["randomseed"] = ParamValue::integer(seed);
      if (type == "tile_generator") n.params["Luminance_Variation-Contrast"] = ParamValue::vec({0.5, 0.0});
      return r.run("n", "output", 128);
    };
    at::Tensor a = run(1), b = run(2);
    CHECK(a.min().item<double>() >= 0.0);
    CHECK(a.max().item<double>() <= 1.0);
    CHECK(a.std().item<double>() > 0.05);  // not degenerate
    CHECK((a - b).abs().mean().item<double>() > 0.02);
    CHECK(avg(a) == Approx(avg(b)).margin(0.1));
    CHECK(a.std().item<double>() == Approx(b.std().item<double>()).epsilon(0.35));
  }
}

TEST_CASE("perlin scale and voronoi scale set the feature size", "[nodes][generators]") {
  auto roughness_of = [](const std::string& type, int scale) {
    Rig r;
    Node& n = r.add("n", type);
    n.params["scale"] = ParamValue::integer(scale);
    at::Tensor x = r.run("n", "output", 128);
    return (x - at::roll(x, 1, 3)).abs().mean().item<double>();
  };
  CHECK(roughness_of("perlin_noise", 16) > 2.0 * roughness_of("perlin_noise", 4));
  CHECK(roughness_of("voronoi", 16) > 2.0 * roughness_of("voronoi", 4));
}

TEST_CASE("tile_generator draws the requested number of tiles", "[nodes][tile_generator]") {
  Rig r;
  Node& t = r.add("t", "tile_generator");
  t.params["Nb_X"] = ParamValue::integer(4);
  t.params["Nb_Y"] = ParamValue::integer(2);
  t.params["Interstice"] = ParamValue::vec({0.5, 0.0, 0.5, 0.0});
  at::Tensor x = r.run("t", "output", 128);
  // Along a row through tile centres: 4 runs of 'on' pixels.
  at::Tensor row = x[0][0][32] > 0.5;
  int runs = 0;
  for (int i = 0; i < 128; ++i)
    if (row[i].item<bool>() && !row[(i + 127) % 128].item<bool>()) ++runs;
  CHECK(runs == 4);
  CHECK(avg(x) == Approx(0.25).margin(0.02));  // half width x half height of every cell
}

TEST_CASE("grayscale conversion weighs the channels", "[nodes][grayscale]") {
  Rig r;
  Node& c = r.add("c", "uniform");
  c.params["outputcolor"] = ParamValue::vec({0.9, 0.3, 0.6, 1.0});
  Node& g = r.add("g", "grayscaleconversion");
  g.params["channelsweights"] = ParamValue::vec({0.5, 0.25, 0.25, 0.0});
  r.g.connect("c", "output", "g", "input1");
  CHECK(avg(r.run("g")) == Approx(0.5 * 0.9 + 0.25 * 0.3 + 0.25 * 0.6).margin(1e-5));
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
  // Central differences of the sine (exact for the discrete operator), scaled as documented.
  at::Tensor dhdu = A * (at::sin(2 * M_PI * (u + 1.0 / R)) - at::sin(2 * M_PI * (u - 1.0 / R))) * (R / 2.0);
  at::Tensor s = -intensity / 64.0 * dhdu;
  at::Tensor nx = s / at::sqrt(s * s + 1.0);
  CHECK(at::allclose(n[0][0][R / 2], nx * 0.5 + 0.5, 1e-9, 1e-9));
  CHECK(at::allclose(n[0][1], at::full({R, R}, 0.5, at::kDouble), 1e-12, 1e-12));  // no slope along v
  CHECK(at::allclose(n[0][2][R / 2], 1.0 / at::sqrt(s * s + 1.0) * 0.5 + 0.5, 1e-9, 1e-9));
}

TEST_CASE("hsl round trip: a hue turn and its inverse give the input back", "[nodes][hsl]") {
  Rig r;
  Node& n = r.add("n", "perlin_noise");
  n.params["scale"] = ParamValue::integer(4);
  Node& cmap = r.add("c", "gradient");
  cmap.params["gradientrgba"] = ParamValue::array({0, 0.8, 0.2, 0.1, 1, 1, 0.1, 0.4, 0.9, 1});
  Node& a = r.add("a", "hsl");
  a.params["hue"] = ParamValue::real(0.5 + 0.15);
  Node& b = r.add("b", "hsl");
  b.params["hue"] = ParamValue::real(0.5 - 0.15);
  r.g.connect("n", "output", "c", "input1");
  r.g.connect("c", "output", "a", "input1");
  r.g.connect("a", "output", "b", "input1");
  seal(r.g);
  Evaluator ev(r.g);
  EvalOptions o;
  o.resolution = 32;
  auto all = ev.evaluate_all(o);
  CHECK((all.at("b:output") - all.at("c:output")).abs().max().item<double>() < 1e-5);
  CHECK((all.at("a:output") - all.at("c:output")).abs().max().item<double>() > 0.1);
}
