// Tests of src/nodes/library/filters/effects/curvature.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_curvature {

using namespace matgraph;
using mgtest::avg;
using mgtest::color;
using mgtest::noise;
using mgtest::Rig;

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

TEST_CASE("curvature adds the embosses of the normal's red along u and green along v", "[nodes][normals_noises]") {
  // A normal map from a noise (at 256 px): out = clamp(ex + ey - 0.5), ex = clamp(0.5 + 0.8 I (R[x + 1] - R[x])),
  // ey = clamp(0.5 +- 0.8 I (G[y + 1] - G[y])), + for DirectX, - for OpenGL.
  for (int format : {0, 1}) {
    INFO("normal_format " << format);
    Rig r;
    noise(r, "h", 8);
    Node& nm = r.add("n", "normal");
    nm.params["intensity"] = ParamValue::real(20.0);
    r.connect("h", "n", "input1");
    Node& x = r.add("x", "curvature");
    x.params["intensity"] = ParamValue::real(2.0);
    x.params["normal_format"] = ParamValue::choice(format);
    r.connect("n", "x", "Input");
    auto all = r.all(256);
    at::Tensor n = all.at("n:output"), red = n.narrow(1, 0, 1), green = n.narrow(1, 1, 1);
    const double k = 0.8 * 2.0, sign = format == 1 ? -1.0 : 1.0;
    at::Tensor ex = at::clamp(0.5 + k * (at::roll(red, {-1}, {3}) - red), 0.0, 1.0);
    at::Tensor ey = at::clamp(0.5 + sign * k * (at::roll(green, {-1}, {2}) - green), 0.0, 1.0);
    CHECK((all.at("x:Output") - at::clamp(ex + ey - 0.5, 0.0, 1.0)).abs().max().item<double>() < 1e-5);
    CHECK((all.at("x:Output") - 0.5).abs().max().item<double>() > 0.01);
  }
}

}  // namespace mgtest::nodes_curvature
