// Behaviour tests for the "extras" family: scratches, fur, fibres, bevel, mesh, polygon, weaves,
// alveolus, parquet, creased, dirt_gradient, splatter_circular.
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

bool extras_harness(const NodeType& t, Node& n) {
  if (t.name == "scratches_generator" || t.name == "scratches_generator_normal") {
    n.params["spline_number"] = ParamValue::integer(12);
    n.params["scratches_amount"] = ParamValue::integer(12);
    n.params["spline_rotation"] = ParamValue::real(0.1);
    n.params["spline_rotation_random"] = ParamValue::real(0.3);
    n.params["spline_scale_random"] = ParamValue::real(0.4);
    n.params["spline_width"] = ParamValue::real(3.0);
    n.params["spline_width_random"] = ParamValue::real(0.5);
    n.params["spline_distortion"] = ParamValue::real(0.3);
    n.params["spline_distortion_random"] = ParamValue::real(0.5);
    n.params["scratches_scale"] = ParamValue::real(0.1);
    n.params["mask_threshold"] = ParamValue::real(0.3);
    n.params["fade_mode"] = ParamValue::integer(3);
    if (t.name == "scratches_generator_normal") n.params["normal_intensity"] = ParamValue::real(2.0);
    return true;
  }
  if (t.name == "scratches_1") {
    n.params["Pattern_size_width"] = ParamValue::real(200.0);
    return true;
  }
  if (t.name == "fur_1") {
    n.params["Disorder"] = ParamValue::real(20.0);
    return true;
  }
  if (t.name == "bevel") {
    n.params["distance"] = ParamValue::real(0.05);
    n.params["smoothing"] = ParamValue::real(0.3);
    n.params["normal_intensity"] = ParamValue::real(2.0);
    return true;
  }
  if (t.name == "creased") {
    n.params["disorder"] = ParamValue::real(0.2);
    n.params["warp_intensity"] = ParamValue::real(0.3);
    n.params["Warp_Intensity"] = ParamValue::real(0.2);
    return true;
  }
  if (t.name == "dirt_gradient") {
    n.params["disorder"] = ParamValue::real(0.2);
    return true;
  }
  if (t.name == "weave_generator") {
    n.params["shape"] = ParamValue::real(0.5);
    n.params["tile_x"] = ParamValue::integer(4);
    n.params["tile_y"] = ParamValue::integer(4);
    return true;
  }
  if (t.name == "splatter_circular") {
    n.params["PatternSize_Random"] = ParamValue::real(0.3);
    n.params["Position_Random"] = ParamValue::real(0.3);
    n.params["Rotation"] = ParamValue::real(0.1);
    n.params["PatternSize"] = ParamValue::vec({0.15, 0.1});
    return true;
  }
  if (t.name == "tile_sampler") {
    n.params["scale_random"] = ParamValue::real(0.3);
    n.params["position_random"] = ParamValue::real(0.2);
    n.params["color_random"] = ParamValue::real(0.5);
    n.params["color_parametrization_multiplier"] = ParamValue::real(0.8);
    return true;
  }
  return false;
}
mgtest::HarnessHook hook(&extras_harness);

}  // namespace

TEST_CASE("extras generators stay in [0,1] and draw something", "[nodes][extras]") {
  for (const char* type : {"scratches_generator", "scratches_1", "scratches_2", "fur_1", "fur_2", "fur_3", "fur_4",
                           "fibers_1", "fibers_2", "mesh_1", "polygon_1", "weave_1", "weave_3", "alveolus", "parquet_1",
                           "creased", "dirt_gradient", "splatter_circular", "tile_sampler"}) {
    INFO(type);
    Rig r(64);
    r.add("x", type);
    at::Tensor out = r.run("x");
    CHECK(out.min().item<double>() >= 0.0);
    CHECK(out.max().item<double>() <= 1.0);
    CHECK(out.max().item<double>() - out.min().item<double>() > 0.2);
  }
}

TEST_CASE("scratches_generator: more and wider scratches cover more, the seed moves them", "[nodes][extras]") {
  auto cover = [](int number, double width, int seed) {
    Rig r(64);
    Node& n = r.add("x", "scratches_generator");
    n.params["spline_number"] = ParamValue::integer(number);
    n.params["spline_width"] = ParamValue::real(width);
    n.params["randomseed"] = ParamValue::integer(seed);
    return r.run("x", "output", 128);
  };
  const double base = avg(cover(32, 2.0, 0));
  CHECK(avg(cover(128, 2.0, 0)) > 2.0 * base);
  CHECK(avg(cover(32, 6.0, 0)) > 1.5 * base);
  at::Tensor a = cover(32, 2.0, 0), b = cover(32, 2.0, 5);
  CHECK((a - b).abs().mean().item<double>() > 0.5 * base);
  CHECK(avg(b) == Approx(avg(a)).epsilon(0.5));
}

TEST_CASE("scratches_generator: the direction follows spline_rotation", "[nodes][extras]") {
  Rig r(64);
  Node& n = r.add("x", "scratches_generator");
  n.params["spline_number"] = ParamValue::integer(64);
  n.params["spline_rotation"] = ParamValue::real(0.0);  // horizontal strokes
  at::Tensor h = r.run("x", "output", 128);
  const double along = (h - at::roll(h, 1, 3)).abs().mean().item<double>();
  const double across = (h - at::roll(h, 1, 2)).abs().mean().item<double>();
  CHECK(across > 2.0 * along);
}

TEST_CASE("bevel: a positive distance ramps inwards, a negative one outwards", "[nodes][extras]") {
  auto run = [](double d) {
    Rig r(64);
    Node& s = r.add("s", "polygon_1");
    s.params["Sides"] = ParamValue::integer(4);
    Node& b = r.add("x", "bevel");
    b.params["distance"] = ParamValue::real(d);
    r.g.connect("s", "output", "x", "input");
    return std::make_pair(r.run("s", "output", 128), r.run("x", "height", 128));
  };
  auto [shape, hin] = run(0.1);
  auto [shape2, hout] = run(-0.1);
  at::Tensor inside = shape > 0.5;
  // Centre of the shape stays white inwards; the edge drops to about 0.
  CHECK(hin[0][0][64][64].item<double>() == Approx(1.0).margin(1e-6));
  CHECK(avg(hin) < avg(shape));
  CHECK(avg(hout) > avg(shape));
  CHECK(at::masked_select(hout, inside).min().item<double>() == Approx(1.0).margin(1e-6));
  CHECK(hout.max().item<double>() <= 1.0);
}

TEST_CASE("polygon_1: the area grows with the number of sides, Gradient is bright at the centre", "[nodes][extras]") {
  auto run = [](int sides, bool grad, bool inv) {
    Rig r(64);
    Node& n = r.add("x", "polygon_1");
    n.params["Sides"] = ParamValue::integer(sides);
    n.params["Gradient"] = ParamValue::boolean(grad);
    n.params["GradientInvert"] = ParamValue::boolean(inv);
    return r.run("x", "output", 128);
  };
  const double tri = avg(run(3, false, false)), sq = avg(run(4, false, false)), circ = avg(run(64, false, false));
  CHECK(tri < sq);
  CHECK(sq < circ);
  CHECK(circ == Approx(M_PI * 0.45 * 0.45).epsilon(0.02));
  at::Tensor g = run(6, true, false), gi = run(6, true, true);
  CHECK(g[0][0][64][64].item<double>() > 0.95);
  CHECK(gi[0][0][64][64].item<double>() < 0.05);
}

TEST_CASE("weave_generator: the gap opens holes, the masks split the opacity", "[nodes][extras]") {
  auto run = [](double gap, const char* slot) {
    Rig r(64);
    Node& n = r.add("x", "weave_generator");
    n.params["gap"] = ParamValue::vec({gap, gap});
    return r.run("x", slot, 128);
  };
  CHECK(avg(run(0.5, "Opacity")) < avg(run(0.1, "Opacity")));
  at::Tensor op = run(0.3, "Opacity"), m1 = run(0.3, "Mask_1"), m2 = run(0.3, "Mask_2");
  CHECK((m1 + m2 - op).abs().max().item<double>() < 1e-6);
  CHECK(avg(m1) == Approx(avg(m2)).epsilon(0.05));
}

TEST_CASE("mesh_1 and weave_1: Tiling sets the number of cells", "[nodes][extras]") {
  for (const char* type : {"mesh_1", "weave_1"}) {
    INFO(type);
    auto run = [&](int tiling) {
      Rig r(64);
      Node& n = r.add("x", type);
      n.params["Tiling"] = ParamValue::integer(tiling);
      return r.run("x", "output", 128);
    };
    at::Tensor a = run(4), b = run(8);
    // The over/under pattern repeats every 2/T of the tile.
    CHECK((a - at::roll(a, 64, 3)).abs().max().item<double>() < 1e-5);
    CHECK((b - at::roll(b, 32, 3)).abs().max().item<double>() < 1e-5);
    CHECK((a - at::roll(a, 16, 3)).abs().mean().item<double>() > 0.01);
  }
}

TEST_CASE("parquet_1: Luminance_Variation spreads the plank brightness", "[nodes][extras]") {
  auto run = [](double lv) {
    Rig r(64);
    Node& n = r.add("x", "parquet_1");
    n.params["Luminance_Variation"] = ParamValue::real(lv);
    return r.run("x", "output", 128);
  };
  CHECK(run(1.0).std().item<double>() > run(0.0).std().item<double>() * 1.2);
}

TEST_CASE("tile_sampler: amounts set the tile count, the patterns differ, color_random darkens", "[nodes][extras]") {
  auto run = [](int xa, int pattern, double crnd) {
    Rig r(64);
    Node& n = r.add("x", "tile_sampler");
    n.params["x_amount"] = ParamValue::integer(xa);
    n.params["pattern"] = ParamValue::integer(pattern);
    n.params["color_random"] = ParamValue::real(crnd);
    return r.run("x", "output", 128);
  };
  at::Tensor a = run(4, 3, 0.0);
  CHECK((a - at::roll(a, 32, 3)).abs().max().item<double>() < 1e-5);
  CHECK((a - at::roll(a, 16, 3)).abs().mean().item<double>() > 0.1);
  CHECK(a.max().item<double>() == Approx(1.0).margin(0.02));
  CHECK(avg(run(4, 1, 0.0)) > avg(run(4, 2, 0.0)));  // a square covers more than a disc
  CHECK(avg(run(4, 2, 0.0)) > avg(run(4, 3, 0.0)));  // a disc more than a paraboloid
  CHECK(avg(run(4, 3, 0.8)) < avg(a));
}

TEST_CASE("scratches_generator_normal: its mask is the scratches, its normal tilts on them only", "[nodes][extras]") {
  auto make = [](Rig& r, const char* type) {
    Node& n = r.add("x", type);
    n.params["spline_number"] = ParamValue::integer(16);
    n.params["spline_width"] = ParamValue::real(4.0);
    if (std::string(type) == "scratches_generator_normal") n.params["normal_intensity"] = ParamValue::real(4.0);
  };
  Rig ra, rb;
  make(ra, "scratches_generator");
  make(rb, "scratches_generator_normal");
  at::Tensor h = ra.run("x", "output", 128), m = rb.run("x", "mask", 128), nrm = rb.run("x", "normal", 128);
  CHECK((h - m).abs().max().item<double>() < 1e-6);
  at::Tensor flat = m.abs() < 1e-6;
  at::Tensor tilt = (nrm.narrow(1, 0, 2) - 0.5).abs().sum(1, true);
  CHECK(at::masked_select(tilt, at::logical_and(flat, at::roll(flat, 1, 3))).mean().item<double>() < 0.02);
  CHECK(tilt.max().item<double>() > 0.1);
}
