// Substance library noise generators built on periodic Perlin octaves (clouds_1/2/3, perlin_noise_zoom,
// perlin_noise_1/2, moisture_noise, fractal_sum_1..4, plasma, fluid) and on per-pixel random lattices
// (white_noise, white_noise_fast, blue_noise_fast, gaussian_noise).
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

// Lattice gradient angles for one octave, as perlin_noise draws them: a seeded angle per lattice
// point, turned by `disorder` (B x 1) times a second seeded angle.
at::Tensor octave_angles(std::int64_t seed, std::int64_t cells, const at::Tensor& disorder,
                         const at::TensorOptions& o) {
  at::Tensor base = ops::uniform_tensor(seed, {1, cells * cells}, o) * (2.0 * M_PI);
  at::Tensor turn = ops::uniform_tensor(seed ^ 0x5bd1e995, {1, cells * cells}, o) * (2.0 * M_PI);
  return base + disorder.view({-1, 1}) * turn;
}

// Maps raw Perlin values (about +-0.7) to [0,1].
at::Tensor to_unit(const at::Tensor& n) { return at::clamp(n * (0.5 / std::sqrt(0.5)) + 0.5, 0.0, 1.0); }

// A fractal sum of `octaves` Perlin octaves, octave k with base_cells 2^k cells per tile and amplitude
// rough^k, normalised by the amplitudes' L2 norm (the contrast of one octave), as fractal_sum_base
// does. Octaves finer than 4 pixels fade out. rough, disorder: B x 1. Returns raw values (about +-0.7).
at::Tensor fractal(NodeContext& c, std::int64_t base_cells, int octaves, const at::Tensor& rough,
                   const at::Tensor& disorder, std::int64_t seed_step = 7919) {
  at::Tensor sum;
  for (int k = 0; k < octaves; ++k) {
    const std::int64_t cells = base_cells << k;
    const double px = static_cast<double>(c.res) / static_cast<double>(cells);
    const double band = std::clamp((px - 2.0) / 2.0, 0.0, 1.0);
    if (band <= 0.0) break;
    at::Tensor amp = at::pow(rough, static_cast<double>(k)).view({-1, 1, 1, 1});
    at::Tensor n =
        ops::perlin(c.res, cells, octave_angles(c.seed() + seed_step * k, cells, disorder, c.options()), c.options());
    at::Tensor term = n * amp * band;
    sum = sum.defined() ? sum + term : term;
  }
  if (!sum.defined()) return at::zeros({c.batch, 1, c.res, c.res}, c.options()) + 0.0 * disorder.view({-1, 1, 1, 1});
  at::Tensor l2 = at::zeros_like(rough);
  for (int k = 0; k < octaves; ++k) l2 = l2 + at::pow(rough, 2.0 * static_cast<double>(k));
  return sum / at::sqrt(l2 + 1e-12).view({-1, 1, 1, 1});
}

struct FractalPreset {
  std::string name, doc;
  std::int64_t base_cells;  // cells of the coarsest octave (times `scale` where the node has one)
  int octaves;
  double roughness;                    // amplitude ratio between octaves
  double contrast;                     // gain around mid grey
  bool has_scale;                      // an integer `scale` parameter multiplies the cells
  std::vector<std::string> disorders;  // names of disorder parameters (summed)
  std::int64_t seed_step = 7919;
};

NodeType make_fractal_preset(const FractalPreset& p) {
  NodeType t;
  t.name = p.name;
  t.category = "generator";
  t.doc = p.doc;
  t.outputs = {def::output(OutputKindRule::Gray, "Noise in [0,1], mean about 0.5.")};
  if (p.has_scale)
    t.params.push_back(
        def::integer("scale", 1, 1, 64, "Multiplies the lattice cells of every octave: higher is finer noise."));
  for (const auto& d : p.disorders)
    t.params.push_back(def::real(d, 0.0, 0.0, 256.0,
                                 "Turns every lattice gradient by a random amount: moves the pattern continuously."));
  t.params.push_back(def::randomseed());
  t.uses_seed = true;
  t.kernel = [p](NodeContext& c) {
    const std::int64_t cells = p.base_cells * (p.has_scale ? std::max<std::int64_t>(1, c.i("scale")) : 1);
    at::Tensor dis = at::zeros({c.batch, 1}, c.options());
    for (const auto& d : p.disorders) dis = dis + c.f(d);
    at::Tensor rough = at::full({c.batch, 1}, p.roughness, c.options());
    c.outputs = {to_unit(fractal(c, cells, p.octaves, rough, dis, p.seed_step) * p.contrast)};
  };
  return t;
}

NodeType make_clouds_1() {
  return make_fractal_preset(
      {"clouds_1",
       "Clouds 1: soft, large cloudy blobs, a fractal sum of 7 Perlin octaves from 3 cells per tile, roughness 0.45. "
       "Approximation: Substance's octave weights and lattice differ; the look (soft clouds) is matched.",
       3,
       7,
       0.45,
       1.2,
       true,
       {"disorder", "Disorder"}});
}
NodeType make_clouds_2() {
  return make_fractal_preset(
      {"clouds_2",
       "Clouds 2: cloudy noise with more mid-scale detail, a fractal sum of 7 Perlin octaves from 4 cells per tile, "
       "roughness 0.55. Approximation: Substance's octave weights and lattice differ.",
       4,
       7,
       0.55,
       1.2,
       true,
       {"disorder"},
       6151});
}
NodeType make_clouds_3() {
  return make_fractal_preset(
      {"clouds_3",
       "Clouds 3: grainy clouds with strong fine detail, a fractal sum of 8 Perlin octaves from 3 cells per tile, "
       "roughness 0.62. Approximation: Substance's octave weights and lattice differ.",
       3,
       8,
       0.62,
       1.2,
       true,
       {"disorder"},
       4093});
}
NodeType make_perlin_1() {
  return make_fractal_preset({"perlin_noise_1",
                              "Perlin Noise 1: fractal Perlin noise, 6 octaves from 4 cells per tile, roughness 0.5. "
                              "Approximation: Substance's octave weights and lattice differ.",
                              4,
                              6,
                              0.5,
                              1.0,
                              false,
                              {},
                              3571});
}
NodeType make_perlin_2() {
  return make_fractal_preset(
      {"perlin_noise_2",
       "Perlin Noise 2: finer fractal Perlin noise, 5 octaves from 8 cells per tile, roughness 0.5. "
       "Approximation: Substance's octave weights and lattice differ.",
       8,
       5,
       0.5,
       1.0,
       false,
       {},
       2713});
}
NodeType make_moisture() {
  return make_fractal_preset({"moisture_noise",
                              "Moisture Noise: blotchy, high-contrast fractal noise (7 octaves from 3 cells per tile, "
                              "roughness 0.6, contrast 1.6). "
                              "Approximation: Substance's octave weights and lattice differ.",
                              3,
                              7,
                              0.6,
                              1.6,
                              true,
                              {"Disorder"},
                              1931});
}
NodeType make_plasma() {
  return make_fractal_preset({"plasma",
                              "Plasma: plasma-like (diamond-square style) fractal noise, 8 Perlin octaves from 2 scale "
                              "cells per tile, roughness 0.55. "
                              "Approximation: Perlin octaves instead of midpoint displacement.",
                              2,
                              8,
                              0.55,
                              1.1,
                              true,
                              {},
                              8731});
}
// fractal_sum_1..4: the fractal_sum_base algorithm (octaves, fade, normalisation) with fixed settings.
NodeType make_fractal_sum_n(int n) {
  struct S {
    std::int64_t min_level;
    int octaves;
    double rough;
  };
  const S s[4] = {{1, 8, 0.5}, {2, 7, 0.6}, {2, 8, 0.45}, {3, 6, 0.5}};
  const S& q = s[n - 1];
  FractalPreset p{"fractal_sum_" + std::to_string(n),
                  "Fractal Sum " + std::to_string(n) + ": fractal_sum_base with MinLevel " +
                      std::to_string(q.min_level) + ", MaxLevel " + std::to_string(q.min_level + q.octaves - 1) +
                      ", Roughness " + std::to_string(q.rough).substr(0, 4) +
                      ". Approximation: Substance's preset levels and roughness are guessed from its look.",
                  std::int64_t{1} << q.min_level,
                  q.octaves,
                  q.rough,
                  1.0,
                  false,
                  {}};
  return make_fractal_preset(p);
}

NodeType make_perlin_zoom() {
  NodeType t;
  t.name = "perlin_noise_zoom";
  t.category = "generator";
  t.doc =
      "Perlin Noise Zoom: fractal Perlin noise seen from a `Distance`: larger is zoomed in (bigger features); the "
      "coarsest "
      "octave has max(1, round(64 / Distance)) cells per tile, 5 octaves, roughness 0.5. "
      "Approximation: Substance's zoom mapping and octave weights differ.";
  t.outputs = {def::output(OutputKindRule::Gray, "Noise in [0,1], mean about 0.5.")};
  t.params = {def::integer("Distance", 8, 1, 256, "Zoom: the coarsest features are about Distance/64 of the tile."),
              def::real("Disorder", 0.0, 0.0, 256.0,
                        "Turns every lattice gradient by a random amount: moves the pattern continuously."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const double d = static_cast<double>(std::max<std::int64_t>(1, c.i("Distance")));
    const std::int64_t cells = std::max<std::int64_t>(1, std::llround(64.0 / d));
    at::Tensor rough = at::full({c.batch, 1}, 0.5, c.options());
    c.outputs = {to_unit(fractal(c, cells, 5, rough, c.f("Disorder"), 5381))};
  };
  return t;
}

NodeType make_fluid() {
  NodeType t;
  t.name = "fluid";
  t.category = "generator";
  t.doc =
      "Fluid: fractal Perlin noise (5 octaves from 4 scale cells per tile) advected along a smooth random flow: "
      "displaced by "
      "d = warp_intensity x Flow / 256 x pattern_size x (two Perlin noises of 2 scale cells), and averaged over 5 "
      "samples spread "
      "along d by Pattern_Lenght, which draws streaks. Approximation: a domain-warped noise, not Substance's fluid "
      "pattern.";
  t.outputs = {def::output(OutputKindRule::Gray, "Noise in [0,1], mean about 0.5.")};
  t.params = {
      def::integer("scale", 1, 1, 32, "Multiplies the cells of the pattern and of the flow: higher is finer."),
      def::real("warp_intensity", 0.5, 0.0, 16.0, "Strength of the flow displacement."),
      def::vec("pattern_size", {1, 1}, 0.0, 8.0, "Horizontal and vertical scale of the displacement."),
      def::real("Pattern_Lenght", 0.5, 0.0, 4.0, "Length of the streaks, relative to the displacement."),
      def::real("Flow", 10.0, 0.0, 256.0, "Displacement distance in pixels at 256 px (times warp_intensity)."),
      def::real("Disorder", 0.0, 0.0, 256.0, "Turns every lattice gradient of the pattern: moves it continuously."),
      def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const std::int64_t sc = std::max<std::int64_t>(1, c.i("scale"));
    at::Tensor rough = at::full({c.batch, 1}, 0.5, c.options());
    at::Tensor pattern = fractal(c, 4 * sc, 5, rough, c.f("Disorder"), 2029);
    at::Tensor zero = at::zeros({c.batch, 1}, c.options());
    const std::int64_t fc = 2 * sc;
    at::Tensor fx = ops::perlin(c.res, fc, octave_angles(c.seed() + 101, fc, zero, c.options()), c.options());
    at::Tensor fy = ops::perlin(c.res, fc, octave_angles(c.seed() + 202, fc, zero, c.options()), c.options());
    at::Tensor k = c.f4("warp_intensity") * c.f4("Flow") / 256.0;
    at::Tensor ps = c.f("pattern_size");
    at::Tensor du = fx * k * ps.select(1, 0).view({c.batch, 1, 1, 1}),
               dv = fy * k * ps.select(1, 1).view({c.batch, 1, 1, 1});
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor len = c.f4("Pattern_Lenght");
    at::Tensor sum;
    for (int j = 0; j < 5; ++j) {
      at::Tensor s = 1.0 + len * (static_cast<double>(j) / 4.0 - 0.5);
      at::Tensor smp = ops::sample_wrap(pattern, u + du * s, v + dv * s);
      sum = sum.defined() ? sum + smp : smp;
    }
    c.outputs = {to_unit(sum * (1.3 / 5.0))};
  };
  return t;
}

// ---- Random lattices ----------------------------------------------------------------------------

// One uniform value per cell of an N x N lattice, N = max(res, 256): area-averaged to res below 256 px,
// so the pattern is the same at every resolution up to 256 px (per pixel above). 1 x 1 x N x N.
at::Tensor random_lattice(std::int64_t seed, std::int64_t res, const at::TensorOptions& o) {
  const std::int64_t n = std::max<std::int64_t>(res, 256);
  return ops::uniform_tensor(seed, {1, 1, n, n}, o);
}
at::Tensor lattice_to_res(const at::Tensor& img, std::int64_t res) {
  if (img.size(2) == res) return img;
  return at::adaptive_avg_pool2d(img, {res, res});
}

NodeType make_white_noise_named(const std::string& name) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc =
      "White noise: an independent uniform value in [0,1] per pixel of a 256 px map (per pixel above 256 px). "
      "Approximation: below 256 px the 256 px lattice is area-averaged, so the pattern is the same at every "
      "resolution.";
  t.outputs = {def::output(OutputKindRule::Gray, "Noise in [0,1], mean 0.5.")};
  t.params = {def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor w = lattice_to_res(random_lattice(c.seed(), c.res, c.options()), c.res);
    c.outputs = {w.expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}
NodeType make_white_noise() { return make_white_noise_named("white_noise"); }
NodeType make_white_noise_fast() { return make_white_noise_named("white_noise_fast"); }

NodeType make_blue_noise_fast() {
  NodeType t;
  t.name = "blue_noise_fast";
  t.category = "generator";
  t.doc =
      "Blue noise: white noise without its low frequencies (minus a Gaussian blur of 1.5 px at 256 px), rescaled to "
      "[0,1]. "
      "Approximation: a high-passed white noise, not Substance's precomputed blue-noise tile.";
  t.outputs = {def::output(OutputKindRule::Gray, "Noise in [0,1], mean 0.5.")};
  t.params = {def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor w = random_lattice(c.seed(), c.res, c.options());
    at::Tensor sigma = at::full({1, 1, 1, 1}, 1.5 / 256.0, c.options());
    at::Tensor hp = w - ops::gaussian_blur(w, sigma);
    hp = lattice_to_res(hp, c.res);
    // White noise has std 1/sqrt(12); its high-passed part about 0.85 of that: map +-2 std to [0,1].
    at::Tensor out = at::clamp(hp * (1.0 / (4.0 * 0.85 / std::sqrt(12.0))) + 0.5, 0.0, 1.0);
    c.outputs = {out.expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

NodeType make_gaussian_noise() {
  NodeType t;
  t.name = "gaussian_noise";
  t.category = "generator";
  t.doc =
      "Gaussian noise: smooth random noise, white noise low-passed by a Gaussian whose width is 1/(4 scale) of the "
      "tile, "
      "normalised to mean 0.5 and std 1/6. Approximation: the filter and normalisation are ours.";
  t.outputs = {def::output(OutputKindRule::Gray, "Noise in [0,1], mean 0.5.")};
  t.params = {def::integer("scale", 10, 1, 256, "Feature density: about scale blobs across the tile."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor w = random_lattice(c.seed(), c.res, c.options()) - 0.5;
    const double sigma = 1.0 / (4.0 * static_cast<double>(std::max<std::int64_t>(1, c.i("scale"))));
    at::Tensor s = ops::gaussian_blur(w, at::full({1, 1, 1, 1}, sigma, c.options()));
    // Std of blurred white noise: sqrt(var / (4 pi sigma^2 N^2)) for N x N cells of variance 1/12.
    const double n = static_cast<double>(w.size(2));
    const double sd = std::sqrt(1.0 / 12.0 / (4.0 * M_PI * sigma * sigma * n * n));
    s = lattice_to_res(s, c.res);
    at::Tensor out = at::clamp(s * (1.0 / (6.0 * std::max(sd, 1e-12))) + 0.5, 0.0, 1.0);
    c.outputs = {out.expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(lib_normals_noises_generators) {
  registry.add(make_clouds_1());
  registry.add(make_clouds_2());
  registry.add(make_clouds_3());
  registry.add(make_perlin_1());
  registry.add(make_perlin_2());
  registry.add(make_moisture());
  registry.add(make_plasma());
  registry.add(make_fractal_sum_n(1));
  registry.add(make_fractal_sum_n(2));
  registry.add(make_fractal_sum_n(3));
  registry.add(make_fractal_sum_n(4));
  registry.add(make_perlin_zoom());
  registry.add(make_fluid());
  registry.add(make_white_noise());
  registry.add(make_white_noise_fast());
  registry.add(make_blue_noise_fast());
  registry.add(make_gaussian_noise());
}

}  // namespace matgraph
