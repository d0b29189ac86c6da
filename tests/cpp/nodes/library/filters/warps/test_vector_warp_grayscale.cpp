// Tests of src/nodes/library/filters/warps/vector_warp_grayscale.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <string>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_vector_warp_grayscale {

using namespace matgraph;
using mgtest::avg;
using mgtest::color;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;
using mgtest::seal;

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

TEST_CASE("vector_warp moves by intensity |w| w; vector_morph travels (RG - 0.5) x amount", "[nodes][filters]") {
  // A uniform vector map (r, g) = (0.7, 0.4): w = (0.4, -0.2), |w| = 0.447. The input is a ramp along u.
  const double wx = 0.4, wy = -0.2, norm = std::sqrt(wx * wx + wy * wy);
  for (const std::string type : {"vector_warp_grayscale", "vector_morph_grayscale"}) {
    INFO(type);
    Rig r;
    stripes(r, "ramp", 1, true);
    color(r, "v", {0.7, 0.4, 0.0, 1.0});
    Node& x = r.add("x", type);
    const bool warp = type == "vector_warp_grayscale";
    x.params[warp ? "intensity" : "amount"] = ParamValue::real(0.3);
    r.link("ramp", "x", "input");
    r.link("v", "x", warp ? "vector_map" : "vector_field");
    // The sampling position along u: warp u + 0.3 |w| wx; morph u + (0.7 - 0.5) x 0.3 (16 equal steps).
    const double shift = warp ? 0.3 * norm * wx : 0.2 * 0.3;
    check_ramp_samples(r.run("x", "output", 128)[0][0], [&](double u, double) { return u + shift; });
  }
  // Without a field, vector_morph moves by the input itself on both axes: a flat input only moves, staying flat.
  Rig r;
  gray(r, "g", 0.9);
  Node& m = r.add("m", "vector_morph_grayscale");
  m.params["amount"] = ParamValue::real(0.5);
  r.link("g", "m", "input");
  CHECK(avg(r.run("m", "output", 32)) == Approx(0.9).margin(1e-5));
}

}  // namespace mgtest::nodes_vector_warp_grayscale
