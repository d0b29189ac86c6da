// Tests of src/nodes/atomic/gradient.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_gradient {

using namespace matgraph;
using mgtest::gray;
using mgtest::Rig;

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

TEST_CASE("gradient map: smooth eases between keys, none holds them, no keys convert grey to colour",
          "[nodes][gradient]") {
  auto at_value = [](double x, std::vector<double> keys, int mode) {
    Rig r;
    gray(r, "i", x);
    Node& m = r.add("m", "gradient");
    m.params["gradientrgba"] = ParamValue::array(std::move(keys));
    m.params["interpmode"] = ParamValue::choice(mode);
    r.g.connect("i", "output", "m", "input1");
    return r.run("m").mean({0, 2, 3});
  };
  const std::vector<double> ramp = {0.2, 0, 0, 0, 1, 0.6, 1, 1, 1, 1};  // black at 0.2 to white at 0.6
  for (double x : {0.1, 0.3, 0.5, 0.7}) {
    INFO("x " << x);
    const double a = std::clamp((x - 0.2) / 0.4, 0.0, 1.0);
    CHECK(at_value(x, ramp, 1)[0].item<double>() == Approx(a).margin(1e-5));                     // linear
    CHECK(at_value(x, ramp, 2)[0].item<double>() == Approx(a * a * (3 - 2 * a)).margin(1e-5));   // smooth
    CHECK(at_value(x, ramp, 0)[0].item<double>() == Approx(x >= 0.6 ? 1.0 : 0.0).margin(1e-5));  // none
    at::Tensor plain = at_value(x, {}, 1);
    CHECK(plain[0].item<double>() == Approx(x).margin(1e-6));
    CHECK(plain[2].item<double>() == Approx(x).margin(1e-6));
    CHECK(plain[3].item<double>() == Approx(1.0).margin(1e-6));
  }
}

}  // namespace mgtest::nodes_gradient
