// Behaviour tests of the Substance library noise generators and normal / PBR utility nodes
// (libmatgraph/src/nodes/lib_normals_noises_*.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "support.hpp"

using namespace matgraph;
using mgtest::avg;
using mgtest::color;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;
using mgtest::seal;

namespace {

const std::vector<std::string> kNoises = {
    "clouds_1",       "clouds_2",         "clouds_3",        "perlin_noise_zoom", "perlin_noise_1", "perlin_noise_2",
    "moisture_noise", "plasma",           "fractal_sum_1",   "fractal_sum_2",     "fractal_sum_3",  "fractal_sum_4",
    "white_noise",    "white_noise_fast", "blue_noise_fast", "gaussian_noise",    "fluid"};
const std::vector<std::string> kFilters = {"hbao",
                                           "ambient_occlusion_2",
                                           "curvature",
                                           "curvature_smooth",
                                           "normal_to_height",
                                           "normal_combine",
                                           "normal_blend",
                                           "normal_normalise",
                                           "normal_color",
                                           "basecolor_metallic_roughness_to_diffuse_specular_glossiness",
                                           "pbr_metal_reflectance"};

bool normals_noises_harness(const NodeType& t, Node& n) {
  if (t.name == "ambient_occlusion_2") {
    // Levels inside (0, 1), so that no pixel sits exactly on a clamp; non-zero equalizer gains.
    n.params["levels"] = ParamValue::vec({0.05, 0.45, 0.95});
    n.params["equalizer"] = ParamValue::vec({0.1, -0.2, 0.3});
    n.params["spreading"] = ParamValue::real(0.1);
    return true;
  }
  if (t.name == "normal_color") {
    // A tilted normal, so that the direction matters.
    n.params["Slope_Angle"] = ParamValue::real(0.08);
    n.params["Direction"] = ParamValue::real(0.3);
    return true;
  }
  if (t.name == "normal_blend") {
    n.params["Opacity"] = ParamValue::real(0.6);
    return true;
  }
  return false;
}
static mgtest::HarnessHook hook(&normals_noises_harness);

double sd(const at::Tensor& t) { return t.std().item<double>(); }
// Mean absolute difference between horizontal neighbours: larger for finer features.
double roughness(const at::Tensor& t) { return (t - at::roll(t, {1}, {3})).abs().mean().item<double>(); }
double corr(const at::Tensor& a, const at::Tensor& b) {
  at::Tensor x = a - a.mean(), y = b - b.mean();
  return ((x * y).sum() / at::sqrt((x * x).sum() * (y * y).sum() + 1e-20)).item<double>();
}

at::Tensor noise(const std::string& type, int seed, int res = 128, const std::function<void(Node&)>& set = {}) {
  Rig r(64);
  Node& n = r.add("x", type);
  n.params["randomseed"] = ParamValue::integer(seed);
  if (set) set(n);
  return r.run("x", "output", res);
}

// A height map (Perlin noise), its normal map and the node under test fed by the normal map.
struct NormalRig : Rig {
  NormalRig() : Rig(64) {
    Node& h = add("h", "perlin_noise");
    h.params["scale"] = ParamValue::integer(4);
    Node& n = add("n", "normal");
    n.params["intensity"] = ParamValue::real(8.0);
    g.connect("h", "output", "n", "input1");
  }
};

}  // namespace

TEST_CASE("library noises are in [0,1], about mid grey, and their seed changes the pattern, not its statistics",
          "[nodes][normals_noises]") {
  for (const auto& type : kNoises) {
    INFO(type);
    at::Tensor a = noise(type, 1), b = noise(type, 2);
    CHECK(a.min().item<double>() >= 0.0);
    CHECK(a.max().item<double>() <= 1.0);
    CHECK(avg(a) == Approx(0.5).margin(0.12));
    CHECK(sd(a) > 0.04);
    CHECK((a - b).abs().mean().item<double>() > 0.03);  // another pattern
    CHECK(avg(a) == Approx(avg(b)).margin(0.1));        // same statistics
    CHECK(sd(a) == Approx(sd(b)).epsilon(0.35));
  }
}

TEST_CASE("noise scale and zoom change the feature size", "[nodes][normals_noises]") {
  for (const std::string type : {"clouds_1", "clouds_2", "clouds_3", "moisture_noise", "plasma", "fluid"}) {
    INFO(type);
    at::Tensor coarse = noise(type, 3, 128, [](Node& n) { n.params["scale"] = ParamValue::integer(1); });
    at::Tensor fine = noise(type, 3, 128, [](Node& n) { n.params["scale"] = ParamValue::integer(4); });
    CHECK(roughness(fine) > 1.5 * roughness(coarse));
  }
  at::Tensor near = noise("perlin_noise_zoom", 3, 128, [](Node& n) { n.params["Distance"] = ParamValue::integer(32); });
  at::Tensor far = noise("perlin_noise_zoom", 3, 128, [](Node& n) { n.params["Distance"] = ParamValue::integer(4); });
  CHECK(roughness(far) > 1.5 * roughness(near));
  at::Tensor g4 = noise("gaussian_noise", 3, 128, [](Node& n) { n.params["scale"] = ParamValue::integer(4); });
  at::Tensor g16 = noise("gaussian_noise", 3, 128, [](Node& n) { n.params["scale"] = ParamValue::integer(16); });
  CHECK(roughness(g16) > 1.5 * roughness(g4));
}

TEST_CASE("disorder moves a cloud pattern continuously", "[nodes][normals_noises]") {
  at::Tensor a = noise("clouds_2", 5, 64);
  at::Tensor b = noise("clouds_2", 5, 64, [](Node& n) { n.params["disorder"] = ParamValue::real(0.01); });
  at::Tensor c = noise("clouds_2", 5, 64, [](Node& n) { n.params["disorder"] = ParamValue::real(0.5); });
  const double small = (a - b).abs().mean().item<double>(), large = (a - c).abs().mean().item<double>();
  CHECK(small > 0.0);
  CHECK(small < 0.2 * large);
}

TEST_CASE("fluid flow displaces the pattern and Pattern_Lenght draws streaks", "[nodes][normals_noises]") {
  at::Tensor still = noise("fluid", 6, 128, [](Node& n) { n.params["Flow"] = ParamValue::real(0.0); });
  at::Tensor moved = noise("fluid", 6, 128, [](Node& n) { n.params["Flow"] = ParamValue::real(40.0); });
  CHECK((still - moved).abs().mean().item<double>() > 0.03);
  at::Tensor streaks = noise("fluid", 6, 128, [](Node& n) {
    n.params["Flow"] = ParamValue::real(40.0);
    n.params["Pattern_Lenght"] = ParamValue::real(3.0);
  });
  CHECK(roughness(streaks) < roughness(moved));  // averaging along the flow smooths across it
}

TEST_CASE("white noise is uniform per pixel at 256 px, blue noise lacks low frequencies", "[nodes][normals_noises]") {
  at::Tensor w = noise("white_noise", 4, 256);
  CHECK(avg(w) == Approx(0.5).margin(0.01));
  CHECK(sd(w) == Approx(1.0 / std::sqrt(12.0)).margin(0.01));
  CHECK(std::abs(corr(w, at::roll(w, {1}, {3}))) < 0.03);  // neighbours independent
  at::Tensor b = noise("blue_noise_fast", 4, 256);
  // Blurred, blue noise keeps far less of its variation than white noise does.
  at::Tensor bw = at::avg_pool2d(w, {8, 8}), bb = at::avg_pool2d(b, {8, 8});
  CHECK(sd(bb) / sd(b) < 0.5 * sd(bw) / sd(w));
}

TEST_CASE("hbao and ambient_occlusion_2: flat is open, a pit is occluded, deeper is darker",
          "[nodes][normals_noises]") {
  for (const std::string type : {"hbao", "ambient_occlusion_2"}) {
    INFO(type);
    const std::string in = type == "hbao" ? "input" : "Source";
    const std::string out = type == "hbao" ? "output" : "ambient_occlusion";
    {
      Rig r(64);
      gray(r, "h", 0.4);
      r.add("x", type);
      r.g.connect("h", "output", "x", in);
      CHECK(avg(r.run("x", out)) == Approx(1.0).margin(1e-4));
    }
    auto pit = [&](double depth) {
      Rig r(64);
      Node& h = r.add("h", "perlin_noise");
      h.params["scale"] = ParamValue::integer(4);
      Node& x = r.add("x", type);
      if (type == "hbao") x.params["height_depth"] = ParamValue::real(depth);
      else x.params["spreading"] = ParamValue::real(depth);
      r.g.connect("h", "output", "x", in);
      at::Tensor ao = r.run("x", out);
      CHECK(ao.min().item<double>() >= 0.0);
      CHECK(ao.max().item<double>() <= 1.0 + 1e-6);
      return ao;
    };
    // Valleys (low height) are darker than ridges.
    Rig hr(64);
    Node& h = hr.add("h", "perlin_noise");
    h.params["scale"] = ParamValue::integer(4);
    at::Tensor height = hr.run("h", "output");
    at::Tensor shallow = pit(0.05), deep = pit(0.3);
    CHECK(corr(deep, height) > 0.3);
    CHECK(avg(deep) < avg(shallow));
  }
}

TEST_CASE("metallic/roughness to diffuse/specular/glossiness follows the PBR conversion", "[nodes][normals_noises]") {
  auto run = [](double metallic, const std::string& slot) {
    Rig r(64);
    color(r, "bc", {0.8, 0.5, 0.2, 1.0});
    gray(r, "m", metallic);
    gray(r, "rough", 0.3);
    r.add("x", "basecolor_metallic_roughness_to_diffuse_specular_glossiness");
    r.g.connect("bc", "output", "x", "basecolor");
    r.g.connect("m", "output", "x", "metallic");
    r.g.connect("rough", "output", "x", "roughness");
    return r.run("x", slot).mean({0, 2, 3});
  };
  at::Tensor d0 = run(0.0, "diffuse"), s0 = run(0.0, "specular"), d1 = run(1.0, "diffuse"), s1 = run(1.0, "specular");
  CHECK(d0[0].item<double>() == Approx(0.8).margin(1e-4));  // dielectric: diffuse is the base colour
  CHECK(d0[2].item<double>() == Approx(0.2).margin(1e-4));
  const double f0 = 1.055 * std::pow(0.04, 1.0 / 2.4) - 0.055;  // 0.04 linear in sRGB
  CHECK(s0[1].item<double>() == Approx(f0).margin(1e-4));
  CHECK(d1[0].item<double>() == Approx(0.0).margin(1e-5));  // metal: no diffuse
  CHECK(s1[0].item<double>() == Approx(0.8).margin(1e-4));  // metal: specular is the base colour
  CHECK(s1[1].item<double>() == Approx(0.5).margin(1e-4));
  CHECK(avg(run(0.5, "glossiness")) == Approx(0.7).margin(1e-5));
}

TEST_CASE("normal utilities: normalise, combine with flat, blend by opacity, uniform colour",
          "[nodes][normals_noises]") {
  const std::vector<double> tilted = {0.75, 0.4, 0.8, 1.0};
  auto unit = [](const at::Tensor& img) {
    at::Tensor n = img.narrow(1, 0, 3) * 2.0 - 1.0;
    return (n * n).sum(1);
  };
  {
    Rig r(64);
    color(r, "a", tilted);
    r.add("x", "normal_normalise");
    r.g.connect("a", "output", "x", "Normal");
    at::Tensor out = r.run("x");
    CHECK(avg(unit(out)) == Approx(1.0).margin(1e-5));
    CHECK(out[0][0][0][0].item<double>() > 0.5);  // direction kept
  }
  for (int q = 0; q < 3; ++q) {
    INFO("blend_quality " << q);
    Rig r(64);
    color(r, "a", {0.7, 0.35, 0.9, 1.0});
    color(r, "flat", {0.5, 0.5, 1.0, 1.0});
    Node& x = r.add("x", "normal_combine");
    x.params["blend_quality"] = ParamValue::choice(q);
    r.g.connect("a", "output", "x", "Input");
    r.g.connect("flat", "output", "x", "Input_1");
    at::Tensor out = r.run("x", "normal");
    Rig r2(64);
    color(r2, "a", {0.7, 0.35, 0.9, 1.0});
    r2.add("y", "normal_normalise");
    r2.g.connect("a", "output", "y", "Normal");
    at::Tensor expect = r2.run("y");
    CHECK((out - expect).abs().max().item<double>() < 1e-4);  // a flat detail changes nothing
  }
  for (double op : {0.0, 1.0}) {
    Rig r(64);
    color(r, "fg", {0.8, 0.5, 0.6, 1.0});
    color(r, "bg", {0.5, 0.5, 1.0, 1.0});
    Node& x = r.add("x", "normal_blend");
    x.params["Opacity"] = ParamValue::real(op);
    r.g.connect("fg", "output", "x", "NormalFG");
    r.g.connect("bg", "output", "x", "NormalBG");
    at::Tensor out = r.run("x");
    CHECK(avg(unit(out)) == Approx(1.0).margin(1e-5));
    if (op == 0.0) CHECK(out[0][0][0][0].item<double>() == Approx(0.5).margin(1e-5));
    else CHECK(out[0][0][0][0].item<double>() > 0.8);
  }
  {
    Rig r(64);
    Node& x = r.add("x", "normal_color");
    x.params["Slope_Angle"] = ParamValue::real(0.125);  // 45 degrees
    x.params["Direction"] = ParamValue::real(0.0);      // towards +x
    at::Tensor out = r.run("x").mean({0, 2, 3});
    CHECK(out[0].item<double>() == Approx(0.5 + 0.5 * std::sqrt(0.5)).margin(1e-5));
    CHECK(out[1].item<double>() == Approx(0.5).margin(1e-5));
    CHECK(out[2].item<double>() == Approx(0.5 + 0.5 * std::sqrt(0.5)).margin(1e-5));
  }
}

TEST_CASE("curvature is white on bumps, and normal_to_height recovers the height", "[nodes][normals_noises]") {
  for (const std::string type : {"curvature", "curvature_smooth", "normal_to_height"}) {
    INFO(type);
    NormalRig r;
    r.add("x", type);
    r.g.connect("n", "output", "x", type == "curvature" || type == "normal_to_height" ? "Input" : "input");
    const std::string slot = type == "curvature" ? "Output" : "height";
    Rig hr(64);
    Node& h = hr.add("h", "perlin_noise");
    h.params["scale"] = ParamValue::integer(4);
    at::Tensor height = hr.run("h", "output");
    at::Tensor out = r.run("x", slot);
    CHECK(out.min().item<double>() >= 0.0);
    CHECK(out.max().item<double>() <= 1.0);
    CHECK(corr(out, height) > (type == "normal_to_height" ? 0.95 : 0.5));
  }
  // A flat normal map has no curvature.
  Rig r(64);
  color(r, "flat", {0.5, 0.5, 1.0, 1.0});
  r.add("x", "curvature");
  r.g.connect("flat", "output", "x", "Input");
  CHECK(avg(r.run("x", "Output")) == Approx(0.5).margin(1e-6));
}

TEST_CASE("pbr_metal_reflectance gives known metal colours", "[nodes][normals_noises]") {
  Rig r(64);
  Node& x = r.add("x", "pbr_metal_reflectance");
  x.params["metal_colors"] = ParamValue::choice(3);  // gold
  at::Tensor out = r.run("x").mean({0, 2, 3});
  CHECK(out[0].item<double>() == Approx(1.0).margin(1e-5));
  CHECK(out[2].item<double>() < 0.7);
}
