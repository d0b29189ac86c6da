// Tests of src/nodes/library/filters/effects/edge_detect.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <vector>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_edge_detect {

using namespace matgraph;
using mgtest::Rig;

at::Tensor detect(const std::function<void(Rig&)>& input, int res, double width, double roundness,
                  double tolerance = 0.0, bool invert = false) {
  Rig r;
  input(r);
  Node& x = r.add("x", "edge_detect");
  x.params["edge_width"] = ParamValue::real(width);
  x.params["edge_roundness"] = ParamValue::real(roundness);
  x.params["tolerance"] = ParamValue::real(tolerance);
  x.params["invert"] = ParamValue::boolean(invert);
  r.link("in", "x", "input");
  return r.run("x", "output", res)[0][0];
}

// Checks that every row of img is 0 on the listed columns and 1 elsewhere.
void check_columns(const at::Tensor& img, const std::vector<int>& dark, double dark_value = 0.0) {
  const int res = static_cast<int>(img.size(1));
  for (int x = 0; x < res; ++x) {
    const bool d = std::find(dark.begin(), dark.end(), x) != dark.end();
    INFO("column " << x);
    CHECK(img.select(1, x).min().item<double>() == Approx(d ? dark_value : 1.0).margin(1e-4));
    CHECK(img.select(1, x).max().item<double>() == Approx(d ? dark_value : 1.0).margin(1e-4));
  }
}

TEST_CASE("edge_detect draws black edges on white beside each step", "[nodes][filters]") {
  CHECK(on_gray("edge_detect", 0.7, "input") == Approx(1.0).margin(1e-6));  // nothing on flat areas
  CHECK(on_gray("edge_detect", 0.7, "input", {{"invert", ParamValue::boolean(true)}}) == Approx(0.0).margin(1e-6));
  auto in = [](Rig& r) { step(r, "in", 1.0); };
  // At 256 px the one-pixel blur differs from the input on the two columns on either side of a step: 127, 128
  // and the wrap's 255, 0. An edge width of 1 adds nothing; the default 2 is a reach of one pixel, nothing.
  check_columns(detect(in, 256, 1.0, 0.0), {0, 127, 128, 255});
  check_columns(detect(in, 256, 2.0, 0.0), {0, 127, 128, 255});
  // edge_width 3.5: a reach of 2.5 px, two more columns on each side.
  check_columns(detect(in, 256, 3.5, 0.0), {253, 254, 255, 0, 1, 2, 125, 126, 127, 128, 129, 130});
  // invert: white edges on black.
  at::Tensor inv = detect(in, 256, 1.0, 0.0, 0.0, true);
  check_columns(1.0 - inv, {0, 127, 128, 255});
  // At 64 px the blur keeps its size in UV (a quarter pixel): a step still marks the two columns beside it.
  check_columns(detect(in, 64, 1.0, 0.0), {0, 31, 32, 63});
}

TEST_CASE("edge_detect: tolerance raises the contrast a full edge needs", "[nodes][filters]") {
  // A step of 0.002: the input differs from its blur by 0.0005 beside it, 0.01 after the x 1/0.05 gain. With
  // tolerance 0 that is past the threshold (0.002 .. 0.0021): a full edge. With tolerance 1 the ramp runs to
  // (1 + 0.2) x 0.01 = 0.012: (0.01 - 0.002) / 0.01 = 0.8 of an edge, 0.2 in the output.
  auto in = [](Rig& r) { step(r, "in", 0.002); };
  check_columns(detect(in, 256, 1.0, 0.0, 0.0), {0, 127, 128, 255});
  check_columns(detect(in, 256, 1.0, 0.0, 1.0), {0, 127, 128, 255}, 0.2);
}

TEST_CASE("edge_detect: edge_roundness closes the gaps between nearby edges", "[nodes][filters]") {
  // A white band six pixels wide (columns 128..133 at 256 px): edges on 127, 128 and 133, 134, a gap of
  // 129..132.
  auto band = [](Rig& r) {
    step(r, "a", 1.0);
    Node& t = r.add("b", "transformation");  // the step moved 6 px right: 1 on 134..255 and 0..5
    t.params["offset"] = ParamValue::vec({-6.0 / 256.0, 0.0});
    r.connect("a", "b", "input1");
    Node& d = r.add("in", "blend");  // a - b: 1 on columns 128..133
    d.params["blendingmode"] = ParamValue::choice(2);
    r.connect("b", "in", "source");
    r.connect("a", "in", "destination");
  };
  check_columns(detect(band, 256, 1.0, 0.0), {127, 128, 133, 134});
  // Roundness 2.1 rounds up to 3 px: dilating covers 125..136, the gap included; the dilation of the inverse
  // takes two columns back from each side: 127..134 stay black.
  check_columns(detect(band, 256, 1.0, 2.1), {127, 128, 129, 130, 131, 132, 133, 134});
  CHECK(at::allclose(detect(band, 256, 1.0, 2.1), detect(band, 256, 1.0, 3.0)));
}

// Brute-force reference of the documented construction: the thresholded difference from the one-pixel box
// blur, dilations over Euclidean disks (strictly closer than the reach), wrapped.
std::vector<float> reference(const at::Tensor& x, double width, double roundness, bool invert) {
  const int R = static_cast<int>(x.size(0));
  auto at_ = [&](const std::vector<float>& a, int y, int c) { return a[((y + R) % R) * R + (c + R) % R]; };
  std::vector<float> in(x.contiguous().data_ptr<float>(), x.contiguous().data_ptr<float>() + R * R), e(R * R);
  for (int y = 0; y < R; ++y)
    for (int c = 0; c < R; ++c) {
      double b = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) b += at_(in, y + dy, c + dx) * (dx ? 0.25 : 0.5) * (dy ? 0.25 : 0.5);
      const double g = std::min(std::abs(in[y * R + c] - b) * 20.0, 1.0);
      e[y * R + c] = static_cast<float>((std::clamp(g, 0.002, 0.0021) - 0.002) / 1e-4);
    }
  auto dilate = [&](const std::vector<float>& m, double reach) {
    std::vector<float> out = m;  // each pixel takes the value of its nearest pixel above 0.5 if that is close
    const int k = static_cast<int>(std::ceil(reach));
    for (int y = 0; y < R; ++y)
      for (int c = 0; c < R; ++c) {
        double best = 1e9;
        for (int dy = -k; dy <= k; ++dy)
          for (int dx = -k; dx <= k; ++dx) {
            const double dist = std::sqrt(dx * dx + dy * dy);
            if (dist < reach && dist < best && at_(m, y + dy, c + dx) > 0.5f) {
              best = dist;
              out[y * R + c] = at_(m, y + dy, c + dx);
            }
          }
      }
    return out;
  };
  const double px = R / 256.0;
  std::vector<float> d = dilate(e, (width - 1.0) * px);
  d = dilate(d, std::ceil(roundness) * px);
  for (float& v : d) v = 1.0f - v;
  d = dilate(d, std::ceil(roundness) * px);
  if (invert)
    for (float& v : d) v = 1.0f - v;
  return d;
}

TEST_CASE("edge_detect follows the construction on thresholded noise", "[nodes][filters]") {
  auto shapes = [](Rig& r) {
    noise(r, "n", 4, 3);
    Node& lv = r.add("in", "levels");
    lv.params["levelinlow"] = ParamValue::vec({0.5, 0, 0, 0});
    lv.params["levelinhigh"] = ParamValue::vec({0.5001, 1, 1, 1});
    r.connect("n", "in", "input1");
  };
  Rig r;
  shapes(r);
  at::Tensor x = r.run("in", "output", 256)[0][0].to(at::kFloat).contiguous();
  struct Case {
    double width, roundness;
    bool invert;
  };
  for (const Case& k : {Case{1.0, 0.0, false}, Case{3.5, 0.0, false}, Case{1.0, 2.1, false}, Case{2.5, 1.5, true},
                        Case{5.0, 3.0, false}}) {
    INFO("edge_width " << k.width << ", edge_roundness " << k.roundness << ", invert " << k.invert);
    at::Tensor out = detect(shapes, 256, k.width, k.roundness, 0.0, k.invert).contiguous();
    std::vector<float> ref = reference(x, k.width, k.roundness, k.invert);
    at::Tensor want = at::from_blob(ref.data(), {256, 256}, at::kFloat).clone();
    CHECK((out - want).abs().max().item<double>() < 1e-4);
    CHECK(sd(want) > 0.1);  // the case is not trivial
  }
}

}  // namespace mgtest::nodes_edge_detect
