// Behaviour tests of the Substance library adjustment and filter nodes (lib_filters_*.cpp).
#include <catch2/catch.hpp>

#include <cctype>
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

bool filters_harness(const NodeType& t, Node& n) {
  const std::string& k = t.name;
  if (k == "histogram_scan") {
    n.params["Position"] = ParamValue::real(0.45);
    n.params["Contrast"] = ParamValue::real(0.3);
  } else if (k == "histogram_select") {
    n.params["contrast"] = ParamValue::real(0.3);
    n.params["range"] = ParamValue::real(0.4);
  } else if (k == "contrast_luminosity" || k == "contrast_luminosity_grayscale") {
    n.params["Contrast"] = ParamValue::real(0.2);
    n.params["Luminosity"] = ParamValue::real(0.05);
  } else if (k == "replace_color") {
    n.params["SourceColor"] = ParamValue::vec({0.5, 0.4, 0.3});
    n.params["TargetColor"] = ParamValue::vec({0.6, 0.3, 0.35});
  } else if (k == "safe_transform" || k == "safe_transform_grayscale") {
    n.params["tile"] = ParamValue::integer(2);
    n.params["rotation"] = ParamValue::real(0.1);  // between two tile-safe steps: both matter
    n.params["offset"] = ParamValue::vec({0.1, 0.05});
  } else if (k == "non_uniform_blur_grayscale") {
    n.params["Intensity"] = ParamValue::real(8.0);
    n.params["Anisotropy"] = ParamValue::real(0.5);
    n.params["Asymmetry"] = ParamValue::real(0.5);
    n.params["Angle"] = ParamValue::real(0.1);
  } else if (k == "edge_detect") {
    n.params["edge_width"] = ParamValue::real(8.0);  // lines at least a pixel wide at 64 px
    n.params["edge_roundness"] = ParamValue::real(1.0);
    n.params["tolerance"] = ParamValue::real(0.3);
  } else if (k == "vector_warp_grayscale") {
    n.params["intensity"] = ParamValue::real(0.1);
  } else if (k == "make_it_tile_patch_grayscale") {
    n.params["Disorder"] = ParamValue::real(0.3);
    n.params["Size_Variation"] = ParamValue::real(30.0);
    n.params["Rotation"] = ParamValue::real(20.0);
    n.params["Rotation_Variation"] = ParamValue::real(30.0);
    n.params["Luminosity_Variation"] = ParamValue::real(0.2);
    n.params["Mask_Size"] = ParamValue::real(0.8);
    n.params["Mask_Warping"] = ParamValue::real(20.0);
    n.params["Pattern_size_width"] = ParamValue::real(90.0);
  } else if (k == "make_it_tile_photo_grayscale") {
    n.params["Mask_Warping_H"] = ParamValue::real(20.0);
    n.params["Mask_Warping_V"] = ParamValue::real(-30.0);
  } else {
    return false;
  }
  return true;
}
mgtest::HarnessHook hook(&filters_harness);

double lo(const at::Tensor& t) { return t.min().item<double>(); }
double hi(const at::Tensor& t) { return t.max().item<double>(); }

// Runs a one-input node on a constant grey value.
double on_gray(const std::string& type, double v, const std::string& slot,
               std::map<std::string, ParamValue> params = {}) {
  Rig r;
  gray(r, "src", v);
  Node& x = r.add("x", type);
  for (auto& [k, p] : params) x.params[k] = p;
  r.link("src", "x", slot);
  return avg(r.run("x"));
}

}  // namespace

TEST_CASE("histogram_scan: position moves the threshold, contrast hardens it", "[nodes][filters]") {
  auto scan = [](double v, double pos, double contrast, bool inv = false) {
    return on_gray("histogram_scan", v, "Input_1",
                   {{"Position", ParamValue::real(pos)},
                    {"Contrast", ParamValue::real(contrast)},
                    {"Invert_Position", ParamValue::boolean(inv)}});
  };
  CHECK(scan(0.5, 0.3, 1.0) == Approx(0.0).margin(1e-6));
  CHECK(scan(0.5, 0.7, 1.0) == Approx(1.0).margin(1e-6));
  CHECK(scan(0.5, 0.3, 1.0, true) == Approx(1.0).margin(1e-6));  // inverted position scans from the other end
  // Monotone in position: more of the image becomes white.
  CHECK(scan(0.5, 0.4, 0.2) <= scan(0.5, 0.6, 0.2));
  CHECK(scan(0.5, 0.5, 0.0) == Approx(0.5).margin(1e-6));
}

TEST_CASE("histogram_range compresses values around the position", "[nodes][filters]") {
  CHECK(on_gray("histogram_range", 0.0, "input") == Approx(0.25).margin(1e-6));
  CHECK(on_gray("histogram_range", 1.0, "input") == Approx(0.75).margin(1e-6));
  CHECK(on_gray("histogram_range", 0.3, "input", {{"range", ParamValue::real(1.0)}}) == Approx(0.3).margin(1e-6));
  CHECK(on_gray("histogram_range", 1.0, "input",
                {{"position", ParamValue::real(0.2)}, {"range", ParamValue::real(0.2)}}) == Approx(0.3).margin(1e-6));
}

TEST_CASE("histogram_select keeps the band around the position", "[nodes][filters]") {
  std::map<std::string, ParamValue> p = {{"position", ParamValue::real(0.6)}, {"range", ParamValue::real(0.2)}};
  CHECK(on_gray("histogram_select", 0.6, "input", p) == Approx(1.0).margin(1e-6));
  CHECK(on_gray("histogram_select", 0.2, "input", p) == Approx(0.0).margin(1e-6));
  CHECK(on_gray("histogram_select", 0.7, "input", p) == Approx(0.5).margin(1e-6));
}

TEST_CASE("invert inverts (colour keeps alpha), and can be switched off", "[nodes][filters]") {
  CHECK(on_gray("invert_grayscale", 0.3, "Source") == Approx(0.7).margin(1e-6));
  CHECK(on_gray("invert_grayscale", 0.3, "Source", {{"invert", ParamValue::boolean(false)}}) ==
        Approx(0.3).margin(1e-6));
  Rig r;
  color(r, "c", {0.2, 0.4, 0.9, 0.6});
  r.add("x", "invert");
  r.link("c", "x", "Source");
  at::Tensor out = r.run("x");
  REQUIRE(out.size(1) == 4);
  CHECK(avg(out.select(1, 0)) == Approx(0.8).margin(1e-6));
  CHECK(avg(out.select(1, 2)) == Approx(0.1).margin(1e-6));
  CHECK(avg(out.select(1, 3)) == Approx(0.6).margin(1e-6));
}

TEST_CASE("contrast_luminosity, convert_to_srgb and replace_color follow their formulas", "[nodes][filters]") {
  CHECK(on_gray("contrast_luminosity_grayscale", 0.5, "Source", {{"Luminosity", ParamValue::real(0.2)}}) ==
        Approx(0.7).margin(1e-6));
  CHECK(on_gray("contrast_luminosity_grayscale", 0.6, "Source", {{"Contrast", ParamValue::real(0.5)}}) ==
        Approx(0.7).margin(1e-6));
  CHECK(on_gray("contrast_luminosity_grayscale", 0.6, "Source", {{"Contrast", ParamValue::real(-0.5)}}) ==
        Approx(0.55).margin(1e-6));
  CHECK(on_gray("convert_to_srgb", 0.5, "input") == Approx(0.735357).margin(1e-4));
  CHECK(on_gray("convert_to_srgb", 0.0, "input") == Approx(0.0).margin(1e-6));
  CHECK(on_gray("convert_to_srgb", 1.0, "input") == Approx(1.0).margin(1e-5));
  Rig r;
  color(r, "c", {0.5, 0.4, 0.3, 1.0});
  Node& x = r.add("x", "replace_color");
  x.params["SourceColor"] = ParamValue::vec({0.5, 0.4, 0.3});
  x.params["TargetColor"] = ParamValue::vec({0.1, 0.8, 0.3});
  r.link("c", "x", "Input");
  at::Tensor out = r.run("x");
  CHECK(avg(out.select(1, 0)) == Approx(0.1).margin(1e-6));
  CHECK(avg(out.select(1, 1)) == Approx(0.8).margin(1e-6));
  CHECK(avg(out.select(1, 2)) == Approx(0.3).margin(1e-6));
}

TEST_CASE("auto_levels stretches the image to exactly [0,1]", "[nodes][filters]") {
  Rig r;
  noise(r, "n");
  Node& h = r.add("h", "histogram_range");
  h.params["range"] = ParamValue::real(0.3);
  r.link("n", "h", "input");
  r.add("x", "auto_levels");
  r.link("h", "x", "Input");
  at::Tensor out = r.run("x");
  CHECK(lo(out) == Approx(0.0).margin(1e-5));
  CHECK(hi(out) == Approx(1.0).margin(1e-5));
  CHECK(on_gray("auto_levels", 0.3, "Input") == Approx(0.5).margin(1e-6));  // a flat image
}

TEST_CASE("rgba_merge and rgb-a_split round-trip the channels", "[nodes][filters]") {
  Rig r;
  gray(r, "r", 0.1);
  gray(r, "g", 0.2);
  gray(r, "b", 0.3);
  gray(r, "a", 0.4);
  r.add("m", "rgba_merge");
  for (const char* ch : {"r", "g", "b", "a"}) r.link(ch, "m", std::string(1, static_cast<char>(std::toupper(*ch))));
  r.add("s", "rgb-a_split");
  r.link("m", "s", "RGBA");
  seal(r.g);
  Evaluator ev(r.g);
  EvalOptions o;
  o.resolution = 16;
  auto all = ev.evaluate_all(o);
  at::Tensor m = all.at("m:output"), rgb = all.at("s:RGB"), a = all.at("s:A");
  for (int i = 0; i < 4; ++i) CHECK(avg(m.select(1, i)) == Approx(0.1 * (i + 1)).margin(1e-6));
  CHECK(a.size(1) == 1);
  CHECK(avg(a) == Approx(0.4).margin(1e-6));
  CHECK(avg(rgb.select(1, 1)) == Approx(0.2).margin(1e-6));
  CHECK(avg(rgb.select(1, 3)) == Approx(1.0).margin(1e-6));
}

TEST_CASE("blurs keep the mean and smooth, highpass centres on grey", "[nodes][filters]") {
  for (const std::string type : {"blur_hq_grayscale", "highpass_grayscale"}) {
    INFO(type);
    Rig r;
    noise(r, "n", 8);
    Node& x = r.add("x", type);
    if (type == "blur_hq_grayscale") x.params["Intensity"] = ParamValue::real(30.0);
    r.link("n", "x", "Source");
    seal(r.g);
    Evaluator ev(r.g);
    EvalOptions o;
    o.resolution = 64;
    auto all = ev.evaluate_all(o);
    at::Tensor in = all.at("n:output"), out = all.at("x:output");
    if (type == "blur_hq_grayscale") {
      CHECK(avg(out) == Approx(avg(in)).margin(1e-5));
      CHECK(out.std().item<double>() < 0.7 * in.std().item<double>());
    } else {
      CHECK(avg(out) == Approx(0.5).margin(0.02));
    }
  }
  CHECK(on_gray("highpass_grayscale", 0.8, "Source") == Approx(0.5).margin(1e-5));
}

TEST_CASE("non_uniform_blur: black Effect leaves the image, white blurs it keeping the mean", "[nodes][filters]") {
  auto run = [](double effect) {
    Rig r;
    noise(r, "n", 8);
    gray(r, "e", effect);
    Node& x = r.add("x", "non_uniform_blur_grayscale");
    x.params["Intensity"] = ParamValue::real(30.0);
    r.link("n", "x", "Source");
    r.link("e", "x", "Effect");
    seal(r.g);
    Evaluator ev(r.g);
    EvalOptions o;
    o.resolution = 64;
    auto all = ev.evaluate_all(o);
    return std::make_pair(all.at("n:output"), all.at("x:output"));
  };
  auto [in0, out0] = run(0.0);
  CHECK((in0 - out0).abs().max().item<double>() < 1e-5);
  auto [in1, out1] = run(1.0);
  CHECK(avg(out1) == Approx(avg(in1)).margin(1e-5));
  CHECK(out1.std().item<double>() < 0.8 * in1.std().item<double>());
}

TEST_CASE("slope_blur: no slope or no intensity leaves the source", "[nodes][filters]") {
  for (int mode : {0, 5, 6}) {
    Rig r;
    noise(r, "n", 4);
    gray(r, "e", 0.4);
    Node& x = r.add("x", "slope_blur_grayscale");
    x.params["mode"] = ParamValue::choice(mode);
    x.params["Intensity"] = ParamValue::real(2.0);
    r.link("n", "x", "Source");
    r.link("e", "x", "Effect");
    seal(r.g);
    Evaluator ev(r.g);
    auto all = ev.evaluate_all(EvalOptions{});
    CHECK((all.at("n:output") - all.at("x:output")).abs().max().item<double>() < 1e-5);
  }
  // max taps never fall below min taps.
  auto run = [](int mode) {
    Rig r;
    noise(r, "n", 4);
    noise(r, "e", 2, 3);
    Node& x = r.add("x", "slope_blur_grayscale");
    x.params["mode"] = ParamValue::choice(mode);
    x.params["Intensity"] = ParamValue::real(0.5);
    r.link("n", "x", "Source");
    r.link("e", "x", "Effect");
    return r.run("x");
  };
  at::Tensor mx = run(5), mn = run(6), bl = run(0);
  CHECK(lo(mx - bl) >= -1e-5);
  CHECK(lo(bl - mn) >= -1e-5);
}

TEST_CASE("safe_transform tiles the image, a random offset moves it, not its statistics", "[nodes][filters]") {
  auto run = [](int tile, int mode, int seed) {
    Rig r;
    noise(r, "n", 4);
    Node& x = r.add("x", "safe_transform_grayscale");
    x.params["tile"] = ParamValue::integer(tile);
    x.params["offset_mode"] = ParamValue::choice(mode);
    x.params["randomseed"] = ParamValue::integer(seed);
    x.params["mipmapmode"] = ParamValue::choice(1);  // no prefilter: compare exact samples
    r.link("n", "x", "input");
    return r.run("x", "output", 64);
  };
  at::Tensor t2 = run(2, 0, 0);
  CHECK((t2 - at::roll(t2, {32}, {3})).abs().max().item<double>() < 1e-5);
  CHECK((t2 - at::roll(t2, {32}, {2})).abs().max().item<double>() < 1e-5);
  at::Tensor a = run(1, 1, 1), b = run(1, 1, 2);
  CHECK((a - b).abs().max().item<double>() > 0.05);
  CHECK(avg(a) == Approx(avg(b)).margin(0.01));
  // A quarter turn is exact with tile-safe rotation.
  Rig r;
  noise(r, "n", 4);
  Node& x = r.add("x", "safe_transform_grayscale");
  x.params["rotation"] = ParamValue::real(0.25);
  x.params["mipmapmode"] = ParamValue::choice(1);
  r.link("n", "x", "input");
  at::Tensor q = r.run("x", "output", 64);
  CHECK(avg(q) == Approx(avg(run(1, 0, 0))).margin(1e-4));
}

TEST_CASE("edge_detect finds the edges of shapes and nothing on flat areas", "[nodes][filters]") {
  CHECK(on_gray("edge_detect", 0.7, "input") == Approx(0.0).margin(1e-5));
  CHECK(on_gray("edge_detect", 0.7, "input", {{"invert", ParamValue::boolean(true)}}) == Approx(1.0).margin(1e-5));
  Rig r;
  Node& n = noise(r, "n", 4);
  (void)n;
  Node& h = r.add("h", "histogram_scan");
  h.params["Position"] = ParamValue::real(0.5);
  h.params["Contrast"] = ParamValue::real(1.0);
  r.link("n", "h", "Input_1");
  r.add("x", "edge_detect");
  r.link("h", "x", "input");
  at::Tensor out = r.run("x", "output", 128);
  CHECK(hi(out) > 0.9);
  CHECK(lo(out) >= 0.0);
  CHECK(avg(out) < 0.5);  // edges are thin
}

TEST_CASE("vector_warp: a neutral vector map leaves the image", "[nodes][filters]") {
  Rig r;
  noise(r, "n", 4);
  color(r, "v", {0.5, 0.5, 0.0, 1.0});
  r.add("x", "vector_warp_grayscale");
  r.link("n", "x", "input");
  r.link("v", "x", "vector_map");
  seal(r.g);
  Evaluator ev(r.g);
  auto all = ev.evaluate_all(EvalOptions{});
  CHECK((all.at("n:output") - all.at("x:output")).abs().max().item<double>() < 1e-5);
}

TEST_CASE("make_it_tile: patches keep the range and the seed moves them, photo blends half-shifted copies",
          "[nodes][filters]") {
  auto patch = [](int seed, double disorder) {
    Rig r;
    noise(r, "n", 4);
    Node& x = r.add("x", "make_it_tile_patch_grayscale");
    x.params["randomseed"] = ParamValue::integer(seed);
    x.params["Disorder"] = ParamValue::real(disorder);
    x.params["Rotation_Variation"] = ParamValue::real(90.0);
    r.link("n", "x", "Source");
    return r.run("x", "output", 64);
  };
  at::Tensor a = patch(1, 0.5), b = patch(2, 0.5);
  CHECK(lo(a) >= 0.0);
  CHECK(hi(a) <= 1.0);
  CHECK((a - b).abs().max().item<double>() > 0.05);
  CHECK(avg(a) == Approx(avg(b)).margin(0.05));
  // A flat source stays flat.
  CHECK(on_gray("make_it_tile_patch_grayscale", 0.4, "Source") == Approx(0.4).margin(1e-5));
  // Photo: with no band (size 0, hard edge) the image is unchanged; a full band is the image shifted by half.
  auto photo = [](double size) {
    Rig r;
    noise(r, "n", 4);
    Node& x = r.add("x", "make_it_tile_photo_grayscale");
    for (const char* s : {"H", "V"}) {
      x.params[std::string("Mask_Size_") + s] = ParamValue::real(size);
      x.params[std::string("Mask_Precision_") + s] = ParamValue::real(1.0);
    }
    r.link("n", "x", "Source");
    seal(r.g);
    Evaluator ev(r.g);
    EvalOptions o;
    o.resolution = 64;
    auto all = ev.evaluate_all(o);
    return std::make_pair(all.at("n:output"), all.at("x:output"));
  };
  auto [in0, out0] = photo(0.0);
  CHECK((in0 - out0).abs().max().item<double>() < 1e-5);
  auto [in1, out1] = photo(1.0);
  CHECK((at::roll(in1, {32, 32}, {2, 3}) - out1).abs().max().item<double>() < 1e-5);
}
