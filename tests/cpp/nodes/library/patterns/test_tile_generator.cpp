// Tests of src/nodes/library/patterns/tile_generator.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>

#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_tile_generator {

using namespace matgraph;
using mgtest::avg;
using mgtest::Rig;

at::Tensor tiles(const std::function<void(Node&)>& set, int res = 128) {
  Rig r;
  Node& t = r.add("t", "tile_generator");
  set(t);
  return r.run("t", "output", res);
}

TEST_CASE("tile_generator draws the requested number of tiles", "[nodes][tile_generator]") {
  Rig r;
  Node& t = r.add("t", "tile_generator");
  t.params["Nb_X"] = ParamValue::integer(4);
  t.params["Nb_Y"] = ParamValue::integer(2);
  t.params["Interstice"] = ParamValue::vec({0.5, 0.0, 0.5, 0.0});
  at::Tensor x = r.run("t", "output", 128);
  // Along a row through tile centres: 4 runs of 'on' pixels.
  at::Tensor row = x[0][0][32] > 0.5;
  int runs = 0;
  for (int i = 0; i < 128; ++i)
    if (row[i].item<bool>() && !row[(i + 127) % 128].item<bool>()) ++runs;
  CHECK(runs == 4);
  CHECK(avg(x) == Approx(0.25).margin(0.02));  // half width x half height of every cell
}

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

TEST_CASE("tile_generator: large randomly rotated tiles are drawn whole, in both layouts", "[nodes][patterns_spots]") {
  // Tiles twice their cell's size, added at low opacity (no overlap reaches 1): the image's total is
  // the tiles' area whatever their rotation, unless some are cut off where they leave the cells
  // visited around each pixel (the random rotation of a Vertical_Offset layout was once ignored there).
  for (bool vertical : {false, true}) {
    INFO("Vertical_Offset " << vertical);
    auto total = [&](double rotation) {
      return avg(tiles([&](Node& t) {
        t.params["Nb_X"] = ParamValue::integer(4);
        t.params["Nb_Y"] = ParamValue::integer(4);
        t.params["Scale"] = ParamValue::real(2.2);
        t.params["BlendingMode"] = ParamValue::choice(0);
        t.params["GlobalOpacity"] = ParamValue::real(0.08);
        t.params["Free_Rotation_Random"] = ParamValue::real(rotation);
        t.params["Vertical_Offset"] = ParamValue::boolean(vertical);
      }));
    };
    const double flat = total(0.0);
    CHECK(flat == Approx(0.08 * 2.2 * 2.2).epsilon(0.02));
    CHECK(total(90.0) == Approx(flat).epsilon(0.02));
  }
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

}  // namespace mgtest::nodes_tile_generator
