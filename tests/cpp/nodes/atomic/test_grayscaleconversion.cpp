// Tests of src/nodes/atomic/grayscaleconversion.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_grayscaleconversion {

using namespace matgraph;
using mgtest::avg;
using mgtest::Rig;

TEST_CASE("grayscale conversion weighs the channels", "[nodes][grayscale]") {
  Rig r;
  Node& c = r.add("c", "uniform");
  c.params["outputcolor"] = ParamValue::vec({0.9, 0.3, 0.6, 1.0});
  Node& g = r.add("g", "grayscaleconversion");
  g.params["channelsweights"] = ParamValue::vec({0.5, 0.25, 0.25, 0.0});
  r.g.connect("c", "output", "g", "input1");
  CHECK(avg(r.run("g")) == Approx(0.5 * 0.9 + 0.25 * 0.3 + 0.25 * 0.6).margin(1e-5));
  // Substance's default weights: 0.33 each, so white becomes 0.99.
  Rig w;
  Node& white = w.add("c", "uniform");
  white.params["outputcolor"] = ParamValue::vec({1.0, 1.0, 1.0, 1.0});
  w.add("g", "grayscaleconversion");
  w.g.connect("c", "output", "g", "input1");
  CHECK(avg(w.run("g")) == Approx(0.99).margin(1e-5));
}

}  // namespace mgtest::nodes_grayscaleconversion
