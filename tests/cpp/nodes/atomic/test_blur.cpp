// Tests of src/nodes/atomic/blur.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_blur {

using namespace matgraph;
using mgtest::avg;
using mgtest::Rig;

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

TEST_CASE("blur is a box of side 2 x intensity pixels whose end pixels count by their coverage", "[nodes][blur]") {
  // A vertical step at column 128 of 256 (0 left, 1 right). intensity 1.5: the box covers 3 whole pixels, so
  // column 127 = 1/3 and 128 = 2/3. intensity 1.25: weights (0.75, 1, 0.75) / 2.5, so 127 = 0.3 and 128 = 0.7.
  // Rows are untouched (the step is the same on every row); intensity 0.4 (under half a pixel) changes nothing.
  for (const auto& [intensity, left, right] :
       {std::tuple<double, double, double>{1.5, 1.0 / 3.0, 2.0 / 3.0}, {1.25, 0.3, 0.7}, {0.4, 0.0, 1.0}}) {
    INFO("intensity " << intensity);
    Rig r;
    step(r, "step");
    Node& b = r.add("b", "blur");
    b.params["intensity"] = ParamValue::real(intensity);
    r.connect("step", "b", "input1");
    at::Tensor out = r.run("b", "output", 256)[0][0];
    CHECK(out.select(1, 127).min().item<double>() == Approx(left).margin(1e-5));
    CHECK(out.select(1, 127).max().item<double>() == Approx(left).margin(1e-5));
    CHECK(out.select(1, 128).min().item<double>() == Approx(right).margin(1e-5));
    CHECK(out.select(1, 125).max().item<double>() == Approx(0.0).margin(1e-5));
    CHECK(out.select(1, 130).min().item<double>() == Approx(1.0).margin(1e-5));
  }
}

}  // namespace mgtest::nodes_blur
