// Behaviour tests for the "patterns_spots" family: tile_generator (current identifiers),
// bnw_spots_1/2/3, cells_1..4, gradient_linear_2/3.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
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

// Mean absolute difference between horizontal neighbours: larger for finer features.
double roughness(const at::Tensor& x) { return (x - at::roll(x, 1, 3)).abs().mean().item<double>(); }

bool patterns_spots_harness(const NodeType& t, Node& n) {
  if (t.name == "bnw_spots_1" || t.name == "bnw_spots_2" || t.name == "bnw_spots_3") {
    n.params["Disorder"] = ParamValue::real(20.0);
    n.params["disorder"] = ParamValue::real(0.1);
    return true;
  }
  if (t.name == "cells_1") {
    n.params["scale"] = ParamValue::integer(4);
    n.params["Disorder"] = ParamValue::real(70.0);
    return true;
  }
  if (t.name == "cells_3") {
    n.params["scale"] = ParamValue::integer(4);
    n.params["Disorder"] = ParamValue::real(50.0);
    n.params["disorder"] = ParamValue::real(0.2);
    n.params["hardness"] = ParamValue::real(0.3);
    n.params["Distance"] = ParamValue::integer(7);
    return true;
  }
  if (t.name == "cells_2" || t.name == "cells_4") {
    n.params["scale"] = ParamValue::integer(4);
    if (t.name == "cells_4") n.params["disorder"] = ParamValue::real(0.7);
    return true;
  }
  if (t.name.size() == 6 && t.name.rfind("dirt_", 0) == 0 && t.name[5] >= '1' && t.name[5] <= '6') {
    n.params["Disorder"] = ParamValue::real(20.0);
    n.params["disorder"] = ParamValue::real(0.1);
    return true;
  }
  if (t.name == "crystal_1" || t.name == "crystal_2") {
    n.params["scale"] = ParamValue::integer(4);
    n.params["Disorder"] = ParamValue::real(70.0);
    return true;
  }
  if (t.name == "stripes") {
    n.params["Width"] = ParamValue::real(0.43);
    n.params["Softness"] = ParamValue::real(0.3);
    n.params["Shift"] = ParamValue::integer(1);
    return true;
  }
  if (t.name == "directional_noise_4") {
    n.params["angle"] = ParamValue::real(0.1);
    return true;
  }
  if (t.name == "anisotropic_noise") {
    n.params["Smoothness"] = ParamValue::real(0.6);
    return true;
  }
  if (t.name.size() == 14 && t.name.rfind("grunge_map_0", 0) == 0) {
    n.params["balance"] = ParamValue::real(0.45);
    n.params["contrast"] = ParamValue::real(0.3);
    n.params["cracks"] = ParamValue::real(0.4);
    return true;
  }
  if (t.name == "tile_generator_color") {
    // The tile_generator harness settings (tests/cpp/support.cpp), plus colours.
    n.params["Position_Random"] = ParamValue::vec({0.8, 0.6});
    n.params["ScaleVariation"] = ParamValue::real(0.2);
    n.params["Luminance_Variation-Contrast"] = ParamValue::vec({0.3, 0.2});
    n.params["Pattern_Type"] = ParamValue::choice(8);
    n.params["Pattern_Specific"] = ParamValue::vec({0.3, 0.0});
    n.params["Interstice"] = ParamValue::vec({0.1, 0.05, 0.15, 0.05});
    n.params["Middle_Size"] = ParamValue::vec({0.1, 0.05});
    n.params["Offset"] = ParamValue::real(0.3);
    n.params["Offset_Random"] = ParamValue::real(0.1);
    n.params["Global_Offset"] = ParamValue::vec({0.013, 0.021});
    n.params["Free_Rotation"] = ParamValue::real(7.0);
    n.params["Free_Rotation_Random"] = ParamValue::real(10.0);
    n.params["Fixed_Rotation_Random"] = ParamValue::real(0.4);
    n.params["RandomMask"] = ParamValue::real(0.3);
    n.params["GlobalOpacity"] = ParamValue::real(0.9);
    n.params["Color"] = ParamValue::vec({0.9, 0.6, 0.3, 1.0});
    n.params["BackgroundColor"] = ParamValue::vec({0.1, 0.2, 0.3, 0.8});
    n.params["Color_Variation"] = ParamValue::real(0.4);
    return true;
  }
  if (t.name == "shape") {
    n.params["Pattern"] = ParamValue::choice(7);  // brick: uses Pattern_Specific
    n.params["Size"] = ParamValue::real(0.6);
    n.params["Size_xy"] = ParamValue::vec({0.9, 0.7});
    n.params["Pattern_Specific"] = ParamValue::real(0.3);
    return true;
  }
  if (t.name == "gradient_linear_3") {
    n.params["position"] = ParamValue::real(0.37);
    return true;
  }
  return false;
}
mgtest::HarnessHook hook(&patterns_spots_harness);

at::Tensor tiles(const std::function<void(Node&)>& set, int res = 128) {
  Rig r;
  Node& t = r.add("t", "tile_generator");
  set(t);
  return r.run("t", "output", res);
}

}  // namespace

TEST_CASE("tile_generator: interstice sets the gaps, offset makes a brick bond", "[nodes][patterns_spots]") {
  // Interstice x 0.5, y 0.25: every tile covers half the width and three quarters of the height.
  at::Tensor a = tiles([](Node& t) {
    t.params["Nb_X"] = ParamValue::integer(4);
    t.params["Nb_Y"] = ParamValue::integer(4);
    t.params["Interstice"] = ParamValue::vec({0.5, 0.0, 0.25, 0.0});
  });
  CHECK(avg(a) == Approx(0.5 * 0.75).margin(0.02));
  // Offset 0.5 shifts odd rows by half a cell: row 0 and row 1 differ, rows 0 and 2 agree.
  at::Tensor b = tiles([](Node& t) {
    t.params["Nb_X"] = ParamValue::integer(4);
    t.params["Nb_Y"] = ParamValue::integer(4);
    t.params["Interstice"] = ParamValue::vec({0.5, 0.0, 0.5, 0.0});
    t.params["Offset"] = ParamValue::real(0.5);
  });
  at::Tensor r0 = b[0][0][16], r1 = b[0][0][48], r2 = b[0][0][80];
  CHECK((r0 - r2).abs().max().item<double>() < 1e-6);
  CHECK((r0 - at::roll(r1, 16, 0)).abs().max().item<double>() < 1e-6);
  CHECK((r0 - r1).abs().mean().item<double>() > 0.5);
}

TEST_CASE("tile_generator: masks, opacity and blending", "[nodes][patterns_spots]") {
  auto base = [](Node& t) {
    t.params["Nb_X"] = ParamValue::integer(8);
    t.params["Nb_Y"] = ParamValue::integer(8);
    t.params["Interstice"] = ParamValue::vec({0.2, 0.0, 0.2, 0.0});
  };
  const double full = avg(tiles(base));
  CHECK(full == Approx(0.64).margin(0.02));
  at::Tensor checker = tiles([&](Node& t) {
    base(t);
    t.params["CheckerMask"] = ParamValue::boolean(true);
  });
  CHECK(avg(checker) == Approx(full / 2).margin(0.01));
  at::Tensor rows = tiles([&](Node& t) {
    base(t);
    t.params["HorizontalMask"] = ParamValue::boolean(true);
  });
  CHECK(avg(rows) == Approx(full / 2).margin(0.01));
  at::Tensor none = tiles([&](Node& t) {
    base(t);
    t.params["RandomMask"] = ParamValue::real(1.0);
  });
  CHECK(avg(none) < 0.02);
  at::Tensor some = tiles([&](Node& t) {
    base(t);
    t.params["RandomMask"] = ParamValue::real(0.5);
  });
  CHECK(avg(some) > 0.15 * full);
  CHECK(avg(some) < 0.85 * full);
  at::Tensor dim = tiles([&](Node& t) {
    base(t);
    t.params["GlobalOpacity"] = ParamValue::real(0.5);
  });
  CHECK(avg(dim) == Approx(full * 0.5).margin(0.01));
  // Overlapping tiles (negative interstice): add sums them (clamped), max keeps the brighter.
  auto overlap = [&](int mode) {
    return tiles([&](Node& t) {
      t.params["Nb_X"] = ParamValue::integer(4);
      t.params["Nb_Y"] = ParamValue::integer(4);
      t.params["Pattern_Type"] = ParamValue::choice(3);  // paraboloid
      t.params["Interstice"] = ParamValue::vec({-0.5, 0.0, -0.5, 0.0});
      t.params["BlendingMode"] = ParamValue::choice(mode);
    });
  };
  at::Tensor add = overlap(0), mx = overlap(1);
  CHECK(avg(add) > avg(mx) + 0.02);
  CHECK(add.max().item<double>() <= 1.0);
}

TEST_CASE("tile_generator: rotation turns the patterns, luminance variation darkens tiles", "[nodes][patterns_spots]") {
  auto bar = [](double degrees) {
    return tiles([&](Node& t) {
      t.params["Nb_X"] = ParamValue::integer(2);
      t.params["Nb_Y"] = ParamValue::integer(2);
      t.params["Interstice"] = ParamValue::vec({0.8, 0.0, 0.2, 0.0});  // a thin vertical bar per cell
      t.params["Free_Rotation"] = ParamValue::real(degrees);
    });
  };
  at::Tensor upright = bar(0.0), turned = bar(90.0);
  CHECK(avg(upright) == Approx(avg(turned)).margin(0.01));                       // same area
  CHECK((upright - turned.transpose(2, 3)).abs().mean().item<double>() < 0.01);  // a quarter turn of a symmetric bar
  at::Tensor lum = tiles([](Node& t) { t.params["Luminance_Variation-Contrast"] = ParamValue::vec({1.0, 0.0}); });
  CHECK(lum.min().item<double>() >= 0.0);
  CHECK(lum.std().item<double>() > 0.1);
  CHECK(avg(lum) == Approx(0.5).margin(0.2));
}

TEST_CASE("bnw_spots: range, seeds change the pattern not its statistics, scale sets the size",
          "[nodes][patterns_spots]") {
  for (const std::string type : {"bnw_spots_1", "bnw_spots_2", "bnw_spots_3"}) {
    INFO(type);
    auto run = [&](int seed, int scale) {
      Rig r;
      Node& n = r.add("n", type);
      n.params["randomseed"] = ParamValue::integer(seed);
      n.params["scale"] = ParamValue::integer(scale);
      return r.run("n", "output", 256);
    };
    at::Tensor a = run(1, 1), b = run(2, 1), fine = run(1, 4);
    CHECK(a.min().item<double>() >= 0.0);
    CHECK(a.max().item<double>() <= 1.0);
    CHECK(a.std().item<double>() > 0.15);  // black and white, not grey
    CHECK(avg(a) == Approx(0.5).margin(0.12));
    CHECK((a - b).abs().mean().item<double>() > 0.1);
    CHECK(avg(a) == Approx(avg(b)).margin(0.1));
    CHECK(a.std().item<double>() == Approx(b.std().item<double>()).epsilon(0.3));
    CHECK(roughness(fine) > 1.5 * roughness(a));
  }
  // Spots 1 are coarser than spots 3.
  Rig r1, r3;
  r1.add("n", "bnw_spots_1");
  r3.add("n", "bnw_spots_3");
  CHECK(roughness(r3.run("n", "output", 256)) > roughness(r1.run("n", "output", 256)));
}

TEST_CASE("cells: borders are dark, edge width and scale act", "[nodes][patterns_spots]") {
  auto run = [](const std::string& type, const std::function<void(Node&)>& set) {
    Rig r;
    Node& n = r.add("n", type);
    set(n);
    return r.run("n", "output", 128);
  };
  for (const std::string type : {"cells_1", "cells_2", "cells_3", "cells_4"}) {
    INFO(type);
    at::Tensor a = run(type, [](Node&) {});
    CHECK(a.min().item<double>() >= 0.0);
    CHECK(a.max().item<double>() <= 1.0);
    CHECK(a.std().item<double>() > 0.05);
    at::Tensor fine = run(type, [](Node& n) { n.params["scale"] = ParamValue::integer(32); });
    CHECK(roughness(fine) > 1.5 * roughness(a));
  }
  // Wider edges: darker on average.
  at::Tensor thin = run("cells_2", [](Node& n) { n.params["edge_width"] = ParamValue::real(0.05); });
  at::Tensor thick = run("cells_2", [](Node& n) { n.params["edge_width"] = ParamValue::real(0.4); });
  CHECK(avg(thick) < avg(thin) - 0.1);
  // cells_4 with no disorder: a regular grid, 0 at every cell centre.
  at::Tensor grid = run("cells_4", [](Node& n) { n.params["disorder"] = ParamValue::real(0.0); });
  CHECK(grid[0][0][8][8].item<double>() < 0.1);  // 8 cells of 16 px: centre of cell (0, 0) near pixel 8
  CHECK(grid[0][0][0][0].item<double>() > 0.6);  // a cell corner
}

TEST_CASE("gradient_linear_2 and _3: symmetric and shifted ramps", "[nodes][patterns_spots]") {
  Rig r2;
  r2.add("g", "gradient_linear_2");
  at::Tensor g2 = r2.run("g", "output", 64);
  at::Tensor row = g2[0][0][10];
  CHECK(row[0].item<double>() < 0.05);
  CHECK(row[63].item<double>() < 0.05);
  CHECK(row.max().item<double>() > 0.95);
  CHECK((row - row.flip(0)).abs().max().item<double>() < 1e-5);  // symmetric
  CHECK(avg(g2) == Approx(0.5).margin(0.01));
  auto peak = [](double position) {
    Rig r;
    Node& n = r.add("g", "gradient_linear_3");
    n.params["position"] = ParamValue::real(position);
    return r.run("g", "output", 128)[0][0][5].argmax().item<std::int64_t>();
  };
  CHECK(peak(0.25) == Approx(32).margin(1));
  CHECK(peak(0.75) == Approx(96).margin(1));
  Rig rv;
  Node& v = rv.add("g", "gradient_linear_2");
  v.params["rotation"] = ParamValue::integer(1);
  at::Tensor gv = rv.run("g", "output", 64);
  CHECK((gv - g2.transpose(2, 3)).abs().max().item<double>() < 1e-5);
}

namespace {
at::Tensor one(const std::string& type, const std::function<void(Node&)>& set, int res = 128) {
  Rig r;
  Node& n = r.add("n", type);
  set(n);
  return r.run("n", "output", res);
}
}  // namespace

TEST_CASE("noises and dirt: ranges, seeds change the pattern not its statistics", "[nodes][patterns_spots]") {
  for (const std::string type : {"anisotropic_noise", "directionnal_noise", "vertical_noise", "directional_noise_4",
                                 "dirt_1", "dirt_2", "dirt_3", "dirt_4", "dirt_5", "dirt_6", "crystal_1", "crystal_2",
                                 "gaussian_spots_1", "gaussian_spots_2", "herb_1", "wood_fibers_1", "wood_fibers_2"}) {
    INFO(type);
    at::Tensor a = one(type, [](Node& n) { n.params["randomseed"] = ParamValue::integer(1); });
    at::Tensor b = one(type, [](Node& n) { n.params["randomseed"] = ParamValue::integer(2); });
    CHECK(a.min().item<double>() >= 0.0);
    CHECK(a.max().item<double>() <= 1.0);
    CHECK(a.std().item<double>() > 0.03);
    CHECK((a - b).abs().mean().item<double>() > 0.01);
    CHECK(avg(a) == Approx(avg(b)).margin(0.12));
  }
}

TEST_CASE("streak noises run along their direction", "[nodes][patterns_spots]") {
  // Along the streaks neighbouring pixels differ less than across them.
  auto along_across = [](const at::Tensor& x) {
    const double du = (x - at::roll(x, 1, 3)).abs().mean().item<double>(),
                 dv = (x - at::roll(x, 1, 2)).abs().mean().item<double>();
    return du / dv;
  };
  CHECK(along_across(one("anisotropic_noise", [](Node&) {})) < 0.5);
  CHECK(along_across(one("anisotropic_noise", [](Node& n) { n.params["rotate"] = ParamValue::boolean(true); })) > 2.0);
  CHECK(along_across(one("directionnal_noise", [](Node&) {})) < 0.5);
  CHECK(along_across(one("vertical_noise", [](Node&) {})) > 2.0);
  CHECK(along_across(one("directional_noise_4", [](Node&) {})) < 0.5);
  CHECK(along_across(one("directional_noise_4", [](Node& n) { n.params["angle"] = ParamValue::real(0.25); })) > 2.0);
  // Smoothness 0 makes hard steps between rows: larger jumps across the rows.
  at::Tensor hard = one("anisotropic_noise", [](Node& n) { n.params["Smoothness"] = ParamValue::real(0.0); });
  at::Tensor soft = one("anisotropic_noise", [](Node& n) { n.params["Smoothness"] = ParamValue::real(1.0); });
  CHECK((hard - at::roll(hard, 1, 2)).abs().max().item<double>() >
        (soft - at::roll(soft, 1, 2)).abs().max().item<double>());
}

TEST_CASE("dirt is sparse white on black", "[nodes][patterns_spots]") {
  for (const std::string type : {"dirt_1", "dirt_2", "dirt_3", "dirt_4", "dirt_5", "dirt_6"}) {
    INFO(type);
    at::Tensor a = one(type, [](Node&) {});
    CHECK(avg(a) < 0.4);
    CHECK((a < 0.01).to(at::kFloat).mean().item<double>() > 0.3);  // mostly black
    CHECK(a.max().item<double>() > 0.9);                           // with white features
  }
}

TEST_CASE("checker_1 and stripes", "[nodes][patterns_spots]") {
  at::Tensor ch = one(
      "checker_1", [](Node& n) { n.params["Tiling"] = ParamValue::integer(2); }, 64);
  CHECK(avg(ch) == Approx(0.5).margin(1e-6));
  CHECK(ch[0][0][8][8].item<double>() == Approx(1.0));
  CHECK(ch[0][0][8][24].item<double>() == Approx(0.0));
  CHECK(ch[0][0][24][24].item<double>() == Approx(1.0));
  // Stripes: the width sets the white share; Stripes the count along a row.
  for (double w : {0.25, 0.5, 0.75}) {
    at::Tensor s = one("stripes", [&](Node& n) { n.params["Width"] = ParamValue::real(w); });
    CHECK(avg(s) == Approx(w).margin(0.02));
  }
  at::Tensor s = one("stripes", [](Node& n) { n.params["Stripes"] = ParamValue::integer(8); });
  at::Tensor row = s[0][0][3] > 0.5;
  int runs = 0;
  for (int i = 0; i < 128; ++i)
    if (row[i].item<bool>() && !row[(i + 127) % 128].item<bool>()) ++runs;
  CHECK(runs == 8);
  // Softness blurs the edges: more grey pixels.
  at::Tensor soft = one("stripes", [](Node& n) { n.params["Softness"] = ParamValue::real(0.8); });
  auto grey = [](const at::Tensor& x) { return ((x > 0.05) & (x < 0.95)).to(at::kFloat).mean().item<double>(); };
  CHECK(grey(soft) > grey(one("stripes", [](Node&) {})) + 0.2);
}

TEST_CASE("shape: size and tiling", "[nodes][patterns_spots]") {
  // A square of Size 0.5 covers a quarter of each cell, at any tiling.
  for (int tiling : {1, 4}) {
    at::Tensor sq = one("shape", [&](Node& n) {
      n.params["Size"] = ParamValue::real(0.5);
      n.params["Tiling"] = ParamValue::integer(tiling);
    });
    CHECK(avg(sq) == Approx(0.25).margin(0.01));
  }
  // A disc of Size 1 touches the cell edges: area pi/4.
  at::Tensor disc = one("shape", [](Node& n) { n.params["Pattern"] = ParamValue::choice(1); });
  CHECK(avg(disc) == Approx(M_PI / 4).margin(0.01));
  // Size_xy stretches: a thin horizontal bar.
  at::Tensor bar = one("shape", [](Node& n) { n.params["Size_xy"] = ParamValue::vec({1.0, 0.1}); });
  CHECK(avg(bar) == Approx(0.1).margin(0.01));
  CHECK(bar[0][0][64][3].item<double>() == Approx(1.0));
  CHECK(bar[0][0][20][64].item<double>() == Approx(0.0));
}

TEST_CASE("grunge maps: balance brightens, contrast spreads, invert inverts", "[nodes][patterns_spots]") {
  for (int i = 1; i <= 15; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "grunge_map_%03d", i);
    const std::string type = name;
    INFO(type);
    at::Tensor a = one(type, [](Node&) {});
    CHECK(a.min().item<double>() >= 0.0);
    CHECK(a.max().item<double>() <= 1.0);
    CHECK(a.std().item<double>() > 0.05);
    at::Tensor bright = one(type, [](Node& n) { n.params["balance"] = ParamValue::real(0.8); });
    CHECK(avg(bright) > avg(a) + 0.15);
    at::Tensor hard = one(type, [](Node& n) { n.params["contrast"] = ParamValue::real(0.8); });
    CHECK(hard.std().item<double>() > 1.5 * a.std().item<double>());
    at::Tensor inv = one(type, [](Node& n) { n.params["invert"] = ParamValue::boolean(true); });
    CHECK((inv - (1.0 - a)).abs().max().item<double>() < 1e-5);
    at::Tensor other = one(type, [](Node& n) { n.params["randomseed"] = ParamValue::integer(5); });
    CHECK((other - a).abs().mean().item<double>() > 0.02);
  }
  // Cracks darken thin lines.
  at::Tensor plain = one("grunge_map_001", [](Node&) {});
  at::Tensor cracked = one("grunge_map_001", [](Node& n) { n.params["cracks"] = ParamValue::real(1.0); });
  CHECK(avg(cracked) < avg(plain) - 0.01);
}

TEST_CASE("tile_generator_color: tiles in Color on BackgroundColor", "[nodes][patterns_spots]") {
  Rig r;
  Node& t = r.add("t", "tile_generator_color");
  t.params["Interstice"] = ParamValue::vec({0.5, 0.0, 0.5, 0.0});
  t.params["Color"] = ParamValue::vec({1.0, 0.5, 0.0, 1.0});
  t.params["BackgroundColor"] = ParamValue::vec({0.0, 0.0, 1.0, 1.0});
  at::Tensor x = r.run("t", "output", 128);
  REQUIRE(x.size(1) == 4);
  // A quarter of the area is tile colour, the rest background.
  CHECK(avg(x.narrow(1, 0, 1)) == Approx(0.25).margin(0.02));
  CHECK(avg(x.narrow(1, 1, 1)) == Approx(0.125).margin(0.01));
  CHECK(avg(x.narrow(1, 2, 1)) == Approx(0.75).margin(0.02));
  // Colour variation darkens tiles by different amounts.
  Rig r2;
  Node& v = r2.add("t", "tile_generator_color");
  v.params["Color_Variation"] = ParamValue::real(0.8);
  at::Tensor y = r2.run("t", "output", 128);
  CHECK(y.narrow(1, 0, 1).std().item<double>() > 0.1);
  CHECK(avg(y.narrow(1, 0, 1)) < 0.8);
}
