// Substance library noises and patterns, family "patterns_spots" (continued): anisotropic_noise,
// directionnal_noise, vertical_noise, directional_noise_4, dirt_1..6, crystal_1/2,
// gaussian_spots_1/2, checker_1, stripes, herb_1, wood_fibers_1/2.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

// Lattice gradient angles turned by `turn` (B, 1) times a second random angle (continuous disorder).
at::Tensor angles(std::int64_t seed, std::int64_t cells, const at::Tensor& turn, const at::TensorOptions& o) {
  at::Tensor base = ops::uniform_tensor(seed, {1, cells * cells}, o) * (2.0 * M_PI);
  at::Tensor t = ops::uniform_tensor(seed ^ 0x6A09E667, {1, cells * cells}, o) * (2.0 * M_PI);
  return base + turn.view({-1, 1}) * t;
}

// A fractal sum of Perlin octaves from `cells` lattice cells per tile, normalised to unit-ish
// amplitude (B x 1 x R x R, about +-1). The first octave is always drawn; finer ones fade out
// below 4 pixels per cell.
at::Tensor fractal(std::int64_t res, std::int64_t seed, std::int64_t cells, int octaves, double rough,
                   const at::Tensor& turn, const at::TensorOptions& o) {
  at::Tensor sum;
  double l2 = 0.0;
  for (int k = 0; k < octaves; ++k) {
    const std::int64_t n = cells << k;
    const double amp = std::pow(rough, k);
    l2 += amp * amp;
    const double band =
        k == 0 ? 1.0 : std::clamp((static_cast<double>(res) / static_cast<double>(n) - 2.0) / 2.0, 0.0, 1.0);
    if (band <= 0.0) break;
    at::Tensor p = ops::perlin(res, n, angles(seed + 104729 * (k + 1), n, turn, o), o) * (amp * band);
    sum = sum.defined() ? sum + p : p;
  }
  return sum * (1.0 / (0.5 * std::sqrt(l2)));
}

// Rescales each image of the batch to zero mean and unit standard deviation (differentiable).
at::Tensor standardise(const at::Tensor& x) {
  at::Tensor m = x.mean({1, 2, 3}, true);
  at::Tensor s = at::sqrt((x - m).pow(2).mean({1, 2, 3}, true) + 1e-12);
  return (x - m) / s;
}

// --- anisotropic_noise ---------------------------------------------------------------------------

// Random values on an nx x ny grid (rows along u), interpolated with a quintic fade along the rows and
// a mix of a steep step and the fade across them (smooth: B x 1 in [0,1]). B x 1 x R x R.
at::Tensor grid_streaks(std::int64_t R, std::int64_t B, std::int64_t nx, std::int64_t ny, std::int64_t seed,
                        const at::Tensor& smooth, const at::TensorOptions& o) {
  at::Tensor vals = ops::uniform_tensor(seed, {1, nx * ny}, o);
  auto [u, v] = ops::uv_grid(R, o);
  at::Tensor x = (u * static_cast<double>(nx) - 0.5).reshape({1, R * R}),
             y = (v * static_cast<double>(ny) - 0.5).reshape({1, R * R});
  at::Tensor x0 = at::floor(x), y0 = at::floor(y);
  at::Tensor tx = ops::fade(x - x0), ty = y - y0;
  at::Tensor wy = ops::mix(at::clamp((ty - 0.5) * 8.0 + 0.5, 0.0, 1.0), ops::fade(ty), smooth);  // (B, RR)
  auto at_cell = [&](const at::Tensor& cx, const at::Tensor& cy) {
    at::Tensor idx = (at::remainder(cy, static_cast<double>(ny)) * static_cast<double>(nx) +
                      at::remainder(cx, static_cast<double>(nx)))
                         .to(at::kLong)
                         .reshape({R * R});
    return vals.index_select(1, idx);
  };
  at::Tensor top = ops::mix(at_cell(x0, y0), at_cell(x0 + 1, y0), tx);
  at::Tensor bottom = ops::mix(at_cell(x0, y0 + 1), at_cell(x0 + 1, y0 + 1), tx);
  return ops::mix(top, bottom, wy).view({-1, 1, R, R}).expand({B, 1, R, R});
}

NodeType make_anisotropic() {
  NodeType t;
  t.name = "anisotropic_noise";
  t.category = "generator";
  t.doc =
      "Streaks: a random grey per cell of an X_Amount x Y_Amount grid, interpolated smoothly along the rows and "
      "with adjustable smoothness across them. Approximation: matgraph's interpolation, not Substance's exact one.";
  t.outputs = {def::output(OutputKindRule::Gray, "The noise in [0,1].")};
  t.params = {def::integer("X_Amount", 2, 1, 1024, "Random values along each row."),
              def::integer("Y_Amount", 16, 1, 1024, "Rows across the tile."),
              def::boolean("Y_By_Resolution", false,
                           "One row per pixel (Y_Amount ignored): resolution dependent, as in Substance."),
              def::boolean("y_amount_by_resolution", false, "The older name of Y_By_Resolution (either turns it on)."),
              def::real("Smoothness", 1.0, 0.0, 1.0, "0: hard steps between rows; 1: smooth transitions."),
              def::boolean("rotate", false, "Turn the streaks a quarter turn (vertical)."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const std::int64_t R = c.res, B = c.batch;
    const auto o = c.options();
    const std::int64_t nx = c.i("X_Amount");
    const std::int64_t ny = (c.i("Y_By_Resolution") != 0 || c.i("y_amount_by_resolution") != 0) ? R : c.i("Y_Amount");
    at::Tensor out = grid_streaks(R, B, nx, ny, c.seed(), c.f("Smoothness").view({-1, 1}), o);
    c.outputs = {c.i("rotate") != 0 ? out.transpose(2, 3).contiguous() : out.contiguous()};
  };
  return t;
}

// --- directional noises --------------------------------------------------------------------------

// Perlin noise of `cells` cells smeared along `angle` (radians, B x 1 x 1 x 1) over `length` UV, standardised
// and mapped to [0,1] with the given contrast.
at::Tensor streaks(NodeContext& c, std::int64_t cells, const at::Tensor& angle, double length, double contrast) {
  const auto o = c.options();
  at::Tensor zero = at::zeros({1, 1}, o);
  at::Tensor n = fractal(c.res, c.seed(), cells, 1, 0.5, zero, o);
  at::Tensor len = at::full({1, 1, 1, 1}, length, o);
  at::Tensor s = standardise(ops::line_blur(n.expand({c.batch, 1, c.res, c.res}), len, angle));
  return at::clamp(s * (0.5 / 3.0 * contrast) + 0.5, 0.0, 1.0);
}

NodeType make_streak_preset(const char* name, const char* doc, bool vertical) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "The noise in [0,1], mean 0.5.")};
  t.params = {def::randomseed()};
  t.uses_seed = true;
  t.kernel = [vertical](NodeContext& c) {
    at::Tensor one = at::ones({1, 1}, c.options());
    // Two layers of streaks: long coarse ones and shorter, finer ones.
    at::Tensor a = grid_streaks(c.res, c.batch, 3, 12, c.seed(), one, c.options());
    at::Tensor b = grid_streaks(c.res, c.batch, 6, 16, c.seed() + 1, one, c.options());
    at::Tensor out = at::clamp((a * 0.65 + b * 0.35 - 0.5) * 1.8 + 0.5, 0.0, 1.0);
    c.outputs = {vertical ? out.transpose(2, 3).contiguous() : out.contiguous()};
  };
  return t;
}

NodeType make_directionnal_noise() {
  return make_streak_preset("directionnal_noise",
                            "Horizontal streaks: random values on a grid of long cells, interpolated smoothly. "
                            "Approximation: Substance's pattern is matched in character only.",
                            false);
}
NodeType make_vertical_noise() {
  return make_streak_preset("vertical_noise",
                            "Vertical streaks: random values on a grid of tall cells, interpolated smoothly. "
                            "Approximation: Substance's pattern is matched in character only.",
                            true);
}

NodeType make_directional_noise_4() {
  NodeType t;
  t.name = "directional_noise_4";
  t.category = "generator";
  t.doc =
      "Streaks along a chosen direction: gradient noise smeared along `angle`. Approximation: Substance's pattern "
      "is matched in character only.";
  t.outputs = {def::output(OutputKindRule::Gray, "The noise in [0,1], mean 0.5.")};
  t.params = {def::integer("scale", 8, 1, 64, "Noise cells across the tile: higher is finer."),
              def::real("angle", 0.0, -1.0, 1.0, "Direction of the streaks in turns (0.25: vertical)."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor a = c.f4("angle") * (2.0 * M_PI);
    c.outputs = {streaks(c, c.i("scale"), a, 0.4, 2.0)};
  };
  return t;
}

// --- dirt_1..6 -----------------------------------------------------------------------------------

struct DirtPreset {
  const char* name;
  const char* doc;
  std::int64_t cells;  // coarsest noise cells (times scale)
  int octaves;
  double threshold;    // in standard deviations: only the peaks above it show
  double gain;         // steepness of the patches' edges
  double smear;        // horizontal smear length (UV), 0 for none
  double speck_cells;  // > 0: multiply by a second, finer noise (dust specks)
};

NodeType make_dirt(const DirtPreset& p) {
  NodeType t;
  t.name = p.name;
  t.category = "generator";
  t.doc = p.doc;
  t.outputs = {def::output(OutputKindRule::Gray, "White dirt on black, in [0,1].")};
  t.params = {def::integer("scale", 1, 1, 64, "Multiplies the number of features across the tile."),
              def::real("Disorder", 0.0, 0.0, 100.0,
                        "Moves the pattern continuously (percent of a full random turn of the noise gradients)."),
              def::real("disorder", 0.0, 0.0, 1.0, "The same as Disorder, in 0-1 units (the two add up)."),
              def::randomseed()};
  t.uses_seed = true;
  const DirtPreset d = p;
  t.kernel = [d](NodeContext& c) {
    const auto o = c.options();
    at::Tensor turn = c.f("Disorder").view({-1, 1}) * 0.01 + c.f("disorder").view({-1, 1});
    const std::int64_t cells = d.cells * c.i("scale");
    at::Tensor n = fractal(c.res, c.seed(), cells, d.octaves, 0.55, turn, o);
    if (d.smear > 0.0) {
      at::Tensor len = at::full({1, 1, 1, 1}, d.smear, o), ang = at::zeros({1, 1, 1, 1}, o);
      n = ops::line_blur(n, len, ang);
    }
    at::Tensor s = standardise(n.expand({c.batch, 1, c.res, c.res}));
    at::Tensor out = at::clamp((s - d.threshold) * d.gain, 0.0, 1.0);
    if (d.speck_cells > 0) {
      at::Tensor zero = at::zeros({1, 1}, o);
      at::Tensor sp = standardise(
          fractal(c.res, c.seed() + 31, static_cast<std::int64_t>(d.speck_cells) * c.i("scale"), 1, 0.5, zero, o));
      out = out * at::clamp(sp * 0.5 + 0.5, 0.0, 1.0);
    }
    c.outputs = {out};
  };
  return t;
}

const char* kDirtApprox =
    " Approximation: a thresholded fractal noise matched in character only, not Substance's pattern.";

NodeType make_dirt_1() {
  static const std::string doc = std::string("Dirt: scattered soft white patches on black.") + kDirtApprox;
  return make_dirt({"dirt_1", doc.c_str(), 2, 4, 0.6, 1.2, 0.0, 0});
}
NodeType make_dirt_2() {
  static const std::string doc = std::string("Dirt 2: smaller, sharper white blotches on black.") + kDirtApprox;
  return make_dirt({"dirt_2", doc.c_str(), 4, 3, 0.9, 2.0, 0.0, 0});
}
NodeType make_dirt_3() {
  static const std::string doc = std::string("Dirt 3 (film dust): sparse fine white specks on black.") + kDirtApprox;
  return make_dirt({"dirt_3", doc.c_str(), 8, 2, 1.4, 3.0, 0.0, 16});
}
NodeType make_dirt_4() {
  static const std::string doc =
      std::string("Dirt 4 (horizontal scratches): white streaks smeared along u on black.") + kDirtApprox;
  return make_dirt({"dirt_4", doc.c_str(), 8, 2, 1.0, 2.0, 0.3, 0});
}
NodeType make_dirt_5() {
  static const std::string doc = std::string("Dirt 5 (white spots): small round white spots on black.") + kDirtApprox;
  return make_dirt({"dirt_5", doc.c_str(), 8, 1, 1.2, 4.0, 0.0, 0});
}
NodeType make_dirt_6() {
  static const std::string doc = std::string("Dirt 6 (white stains): large soft white stains on black.") + kDirtApprox;
  return make_dirt({"dirt_6", doc.c_str(), 2, 3, 0.4, 0.8, 0.0, 0});
}

// --- crystal_1/2 ---------------------------------------------------------------------------------

// Worley cells with a random tilted plane per cell: faceted grey levels. Returns (facets, f2 - f1).
std::pair<at::Tensor, at::Tensor> facets(NodeContext& c, std::int64_t S, const at::Tensor& jitter) {
  const std::int64_t R = c.res, B = c.batch;
  const auto o = c.options();
  const double fs = static_cast<double>(S);
  at::Tensor jx = ops::uniform_tensor(c.seed(), {1, S * S}, o) - 0.5,
             jy = ops::uniform_tensor(c.seed() + 1, {1, S * S}, o) - 0.5;
  at::Tensor base = ops::uniform_tensor(c.seed() + 2, {1, S * S}, o) * 0.6 + 0.2;
  at::Tensor gx = (ops::uniform_tensor(c.seed() + 3, {1, S * S}, o) - 0.5) * 0.8,
             gy = (ops::uniform_tensor(c.seed() + 4, {1, S * S}, o) - 0.5) * 0.8;
  auto [u, v] = ops::uv_grid(R, o);
  at::Tensor x = (u * fs).reshape({1, R * R}), y = (v * fs).reshape({1, R * R});
  at::Tensor cx = at::floor(x), cy = at::floor(y);
  at::Tensor f1 = at::full({B, R * R}, 1e9, o), f2 = f1.clone(), val = at::zeros({B, R * R}, o);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      at::Tensor nx = cx + dx, ny = cy + dy;
      at::Tensor idx = (at::remainder(ny, fs) * fs + at::remainder(nx, fs)).to(at::kLong).reshape({R * R});
      at::Tensor px = nx + 0.5 + jitter * jx.index_select(1, idx), py = ny + 0.5 + jitter * jy.index_select(1, idx);
      at::Tensor ox = x - px, oy = y - py;
      at::Tensor d = at::sqrt(ox * ox + oy * oy + 1e-12);
      at::Tensor plane = base.index_select(1, idx) + gx.index_select(1, idx) * ox + gy.index_select(1, idx) * oy;
      at::Tensor closer = d < f1;
      f2 = at::where(closer, f1, at::minimum(f2, d));
      val = at::where(closer, plane.expand({B, R * R}), val);
      f1 = at::where(closer, d, f1);
    }
  return {at::clamp(val, 0.0, 1.0).view({B, 1, R, R}), (f2 - f1).view({B, 1, R, R})};
}

NodeType make_crystal(const char* name, const char* doc, bool edged) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "The facets in [0,1].")};
  t.params = {def::integer("scale", 8, 1, 128, "Facets across the tile."),
              def::real("Disorder", 100.0, 0.0, 100.0, "Jitter of the facet centres in percent: 0 is a regular grid."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [edged](NodeContext& c) {
    auto [val, edge] = facets(c, c.i("scale"), c.f("Disorder").view({-1, 1}) * 0.01);
    c.outputs = {edged ? val * at::clamp(edge * 5.0, 0.0, 1.0) : val};
  };
  return t;
}

NodeType make_crystal_1() {
  return make_crystal("crystal_1",
                      "Crystal: flat-shaded facets, a random tilted grey plane per Worley cell. Approximation: "
                      "a Worley look-alike, not Substance's exact pattern.",
                      false);
}
NodeType make_crystal_2() {
  return make_crystal("crystal_2",
                      "Crystal 2: facets like crystal_1 with dark grooves along the cell borders. Approximation: "
                      "a Worley look-alike, not Substance's exact pattern.",
                      true);
}

// --- gaussian_spots_1/2 --------------------------------------------------------------------------

NodeType make_gauss_spots(const char* name, const char* doc, std::int64_t cells, double sigma_lo, double sigma_hi) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "White Gaussian spots on black, in [0,1].")};
  t.params = {def::randomseed()};
  t.uses_seed = true;
  t.kernel = [cells, sigma_lo, sigma_hi](NodeContext& c) {
    const std::int64_t R = c.res, S = cells;
    const auto o = c.options();
    const double fs = static_cast<double>(S);
    at::Tensor jx = ops::uniform_tensor(c.seed(), {1, S * S}, o) - 0.5,
               jy = ops::uniform_tensor(c.seed() + 1, {1, S * S}, o) - 0.5;
    at::Tensor sg = ops::uniform_tensor(c.seed() + 2, {1, S * S}, o) * (sigma_hi - sigma_lo) + sigma_lo;
    at::Tensor amp = ops::uniform_tensor(c.seed() + 3, {1, S * S}, o) * 0.6 + 0.4;
    auto [u, v] = ops::uv_grid(R, o);
    at::Tensor x = (u * fs).reshape({1, R * R}), y = (v * fs).reshape({1, R * R});
    at::Tensor cx = at::floor(x), cy = at::floor(y);
    at::Tensor out = at::zeros({1, R * R}, o);
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        at::Tensor nx = cx + dx, ny = cy + dy;
        at::Tensor idx = (at::remainder(ny, fs) * fs + at::remainder(nx, fs)).to(at::kLong).reshape({R * R});
        at::Tensor ox = x - (nx + 0.5 + jx.index_select(1, idx)), oy = y - (ny + 0.5 + jy.index_select(1, idx));
        at::Tensor s = sg.index_select(1, idx);
        out = out + amp.index_select(1, idx) * at::exp(-(ox * ox + oy * oy) / (2.0 * s * s));
      }
    c.outputs = {at::clamp(out, 0.0, 1.0).view({1, 1, R, R}).expand({c.batch, 1, R, R}).contiguous()};
  };
  return t;
}

NodeType make_gaussian_spots_1() {
  return make_gauss_spots("gaussian_spots_1",
                          "A few large soft Gaussian spots at random places. Approximation: matgraph's own "
                          "random layout, not Substance's.",
                          4, 0.12, 0.3);
}
NodeType make_gaussian_spots_2() {
  return make_gauss_spots("gaussian_spots_2",
                          "Many small soft Gaussian spots at random places. Approximation: matgraph's own "
                          "random layout, not Substance's.",
                          12, 0.1, 0.25);
}

// --- checker_1, stripes --------------------------------------------------------------------------

// The +-1 square wave of period 1 (+1 on [0, 0.5)) averaged over a window of half width h centred at x:
// exact box-filter antialiasing, via the wave's integral (a triangle wave).
at::Tensor square_wave_box(const at::Tensor& x, double h) {
  auto tri = [](const at::Tensor& z) {
    at::Tensor f = z - at::floor(z);
    return at::where(f < 0.5, f, 1.0 - f);  // integral of the square wave
  };
  return (tri(x + h) - tri(x - h)) / (2.0 * h);
}

NodeType make_checker_1() {
  NodeType t;
  t.name = "checker_1";
  t.category = "generator";
  t.doc = "A black and white checkerboard of `Tiling` x `Tiling` pairs of squares, box-filtered at the edges.";
  t.outputs = {def::output(OutputKindRule::Gray, "The checker, white in the top-left square.")};
  t.params = {def::integer("Tiling", 1, 1, 256, "Pairs of squares across the tile.")};
  t.kernel = [](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const double n = static_cast<double>(c.i("Tiling"));
    const double h = 0.5 * n / static_cast<double>(c.res);
    at::Tensor out = 0.5 + 0.5 * square_wave_box(u * n, h) * square_wave_box(v * n, h);
    c.outputs = {at::clamp(out, 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

NodeType make_stripes() {
  NodeType t;
  t.name = "stripes";
  t.category = "generator";
  t.doc =
      "Parallel white stripes, `Stripes` per tile, slanted by `Shift` periods across the tile, with width and soft "
      "edges. Approximation: Substance's Align and Filtering options are simplified.";
  t.outputs = {def::output(OutputKindRule::Gray, "The stripes in [0,1].")};
  t.params = {def::integer("Stripes", 10, 1, 256, "Stripes across the tile."),
              def::integer("Shift", 0, -256, 256,
                           "Slant: each stripe moves this many periods from the top to the bottom of the tile."),
              def::real("Width", 0.5, 0.0, 1.0, "Width of a stripe relative to its period."),
              def::real("Softness", 0.0, 0.0, 1.0, "Blur of the stripe edges relative to the stripe width."),
              def::choice("Align", {"center", "edge"}, 0, "Stripes centred on the period, or starting at its edge."),
              def::boolean("Filtering", true, "Antialias the edges over a pixel.")};
  t.kernel = [](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const double n = static_cast<double>(c.i("Stripes")), shift = static_cast<double>(c.i("Shift"));
    at::Tensor w = c.f4("Width"), soft = c.f4("Softness");
    at::Tensor p = u * n + v * shift + (c.i("Align") == 1 ? 0.0 : 0.5);
    at::Tensor f = p - at::floor(p);
    at::Tensor d = at::abs(f - 0.5);  // 0 at the stripe centre, 0.5 halfway between stripes
    // The edge ramp: softness (in periods) plus one pixel when filtered, in period units.
    const double pix = c.i("Filtering") != 0 ? std::sqrt(n * n + shift * shift) / static_cast<double>(c.res) : 1e-6;
    at::Tensor ramp = at::sqrt((soft * w).pow(2) + pix * pix);
    at::Tensor out = at::clamp((0.5 * w - d) / ramp + 0.5, 0.0, 1.0);
    c.outputs = {out.expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

// --- herb_1, wood_fibers_1/2 ---------------------------------------------------------------------

NodeType make_streak_node(const char* name, const char* doc, std::int64_t cells, double angle_deg, double length,
                          double contrast, double threshold) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "The pattern in [0,1].")};
  t.params = {def::randomseed()};
  t.uses_seed = true;
  t.kernel = [=](NodeContext& c) {
    at::Tensor a = at::full({c.batch, 1, 1, 1}, angle_deg * M_PI / 180.0, c.options());
    at::Tensor s = streaks(c, cells, a, length, contrast);
    c.outputs = {threshold > 0 ? at::clamp((s - threshold) / (1.0 - threshold), 0.0, 1.0) : s};
  };
  return t;
}

NodeType make_herb_1() {
  return make_streak_node("herb_1",
                          "Herb: thin bright vertical blades on dark, smeared noise thresholded. Approximation: "
                          "matched in character only, not Substance's pattern.",
                          16, 90.0, 0.15, 3.0, 0.45);
}
NodeType make_wood_fibers_1() {
  return make_streak_node("wood_fibers_1",
                          "Wood fibers: long horizontal fibres, noise smeared along u. Approximation: "
                          "matched in character only, not Substance's pattern.",
                          16, 0.0, 0.6, 2.5, 0.0);
}
NodeType make_wood_fibers_2() {
  return make_streak_node("wood_fibers_2",
                          "Wood noise: soft horizontal grain, coarser noise smeared along u. Approximation: "
                          "matched in character only, not Substance's pattern.",
                          8, 0.0, 0.35, 2.0, 0.0);
}

}  // namespace

MATGRAPH_REGISTER_NODES(lib_patterns_spots_more) {
  registry.add(make_herb_1());
  registry.add(make_wood_fibers_1());
  registry.add(make_wood_fibers_2());
  registry.add(make_anisotropic());
  registry.add(make_directionnal_noise());
  registry.add(make_vertical_noise());
  registry.add(make_directional_noise_4());
  registry.add(make_dirt_1());
  registry.add(make_dirt_2());
  registry.add(make_dirt_3());
  registry.add(make_dirt_4());
  registry.add(make_dirt_5());
  registry.add(make_dirt_6());
  registry.add(make_crystal_1());
  registry.add(make_crystal_2());
  registry.add(make_gaussian_spots_1());
  registry.add(make_gaussian_spots_2());
  registry.add(make_checker_1());
  registry.add(make_stripes());
}

}  // namespace matgraph
