// Tests of src/nodes/library/filters/tiling (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_tiling {

using namespace matgraph;
using mgtest::avg;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;
using mgtest::seal;

TEST_CASE("make_it_tile_patch keeps the range and the seed moves the patches", "[nodes][filters]") {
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
}

// make_it_tile_photo on a noise at 64 px: the input and the output.
std::pair<at::Tensor, at::Tensor> photo(const std::function<void(Node&)>& set = {}) {
  Rig r;
  noise(r, "n", 4);
  Node& x = r.add("x", "make_it_tile_photo_grayscale");
  if (set) set(x);
  r.link("n", "x", "Source");
  auto all = r.all(64);
  return {all.at("n:output")[0][0], all.at("x:output")[0][0]};
}

// Distance (UV, wrapped) from pixel (row, col) at 64 px to the patch centres (0.5, 0) and (0, 0.5).
double patch_distance(int row, int col) {
  auto d = [](double a, double b) {
    const double x = std::abs(a - b);
    return std::min(x, 1.0 - x);
  };
  const double u = (col + 0.5) / 64.0, v = (row + 0.5) / 64.0;
  return std::min(std::hypot(d(u, 0.5), d(v, 0.0)), std::hypot(d(u, 0.0), d(v, 0.5)));
}

TEST_CASE("make_it_tile_photo covers the border with the tile's middle", "[nodes][filters]") {
  CHECK(on_gray("make_it_tile_photo_grayscale", 0.4, "Source") == Approx(0.4).margin(1e-5));  // flat stays flat
  // Defaults: bands of 1 - (2t - 1)^2 from 0.9 to 0.95, i.e. |2t - 1| < 0.316 (t in 0.342..0.658) is in the cross.
  auto [in, out] = photo();
  auto cross = [](int i) { return std::abs(2.0 * (i + 0.5) / 64.0 - 1.0) < 0.34; };
  int middle = 0, border = 0;
  for (int row = 0; row < 64; ++row)
    for (int col = 0; col < 64; ++col) {
      if (patch_distance(row, col) < 0.16) continue;         // the patches (radius 1/8, warped a little)
      const int r2 = (row + 32) % 64, c2 = (col + 32) % 64;  // where the output's pixel comes from, shifted
      INFO("pixel " << row << ", " << col);
      if (!cross(r2) && !cross(c2)) {
        // Outside the cross: the half shift twice, i.e. the input itself.
        CHECK(out[row][col].item<double>() == Approx(in[row][col].item<double>()).margin(1e-5));
        ++middle;
      }
      if (c2 == 32 && std::abs(2.0 * (r2 + 0.5) / 64.0 - 1.0) < 0.8) {
        // On the left border (column 0): the input's middle column, from half a tile down.
        CHECK(out[row][col].item<double>() == Approx(in[r2][c2].item<double>()).margin(1e-5));
        ++border;
      }
    }
  CHECK(middle > 1000);
  CHECK(border > 30);
  // The patch at the top border's midpoint (row 0, column 32) takes the image a quarter tile up and left:
  // there the image is the input shifted by half a tile, so the input at (48, 16), weighted by the bump.
  const double bump = 1.0 - 32.0 / 4096.0;
  CHECK(out[0][32].item<double>() ==
        Approx(bump * in[48][16].item<double>() + (1 - bump) * in[0][32].item<double>()).margin(0.01));
  // Without bands (Mask_Size 0) only the patches change the image.
  auto [in0, out0] = photo([](Node& x) {
    x.params["Mask_Size_H"] = ParamValue::real(0.0);
    x.params["Mask_Size_V"] = ParamValue::real(0.0);
  });
  for (int row = 0; row < 64; ++row)
    for (int col = 0; col < 64; ++col)
      if (patch_distance(row, col) > 0.16)
        CHECK(out0[row][col].item<double>() == Approx(in0[row][col].item<double>()).margin(1e-5));
  // Mask_Warping bends the bands' outlines: the output changes, but only near them.
  auto [inw, outw] = photo([](Node& x) { x.params["Mask_Warping_H"] = ParamValue::real(60.0); });
  CHECK((outw - out).abs().max().item<double>() > 0.01);
}

TEST_CASE("make_it_tile_photo warps each band there and back along its own axis", "[nodes][filters]") {
  // Horizontal stripes drive the warps with values that change along v only: the vertical band, warped along u
  // by +k drive then -k drive, comes back exactly, so Mask_Warping_V changes nothing; the horizontal band,
  // warped along v where the drive changes, moves.
  auto run = [](const std::string& param, double warping) {
    Rig r;
    stripes(r, "s", 3, false);
    Node& x = r.add("x", "make_it_tile_photo_grayscale");
    x.params[param] = ParamValue::real(warping);
    r.link("s", "x", "Source");
    return r.run("x", "output", 64);
  };
  const double v = (run("Mask_Warping_V", 60.0) - run("Mask_Warping_V", 0.0)).abs().mean().item<double>();
  const double h = (run("Mask_Warping_H", 60.0) - run("Mask_Warping_H", 0.0)).abs().mean().item<double>();
  INFO("mean change: vertical band " << v << ", horizontal band " << h);
  CHECK(v < 0.1 * h);  // only the two bilinear resamplings of the band are left
}

}  // namespace mgtest::nodes_tiling
