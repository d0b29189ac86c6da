#pragma once
// Shared by the node files `fibers_1.cpp`, `fibers_2.cpp`, `fur_1.cpp`, `fur_2.cpp`, `fur_3.cpp`, `fur_4.cpp`,
// `scratches_1.cpp`, `scratches_2.cpp`, `scratches_generator.cpp`, `scratches_generator_normal.cpp` (internal to
// the nodes area).

#include <algorithm>
#include <cmath>
#include <map>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::strokes {

// Splats weights w at UV positions (x, y), all B x P, into a B x 1 x R x R density (weight per UV
// area), bilinearly and wrapping at the borders.
inline at::Tensor splat(const at::Tensor& x, const at::Tensor& y, const at::Tensor& w, std::int64_t B, std::int64_t R) {
  const double r = static_cast<double>(R);
  at::Tensor fx = x * r - 0.5, fy = y * r - 0.5;
  at::Tensor x0 = at::floor(fx.detach()), y0 = at::floor(fy.detach());
  at::Tensor tx = fx - x0, ty = fy - y0;
  at::Tensor base = at::arange(B, x.options().dtype(at::kLong)).view({B, 1}) * (R * R);
  at::Tensor out = at::zeros({B * R * R}, x.options());
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx) {
      at::Tensor ix = ops::wrap(x0 + dx, r).to(at::kLong), iy = ops::wrap(y0 + dy, r).to(at::kLong);
      at::Tensor wt = w * (dx ? tx : 1.0 - tx) * (dy ? ty : 1.0 - ty);
      out = out.index_add(0, (base + iy * R + ix).reshape({-1}), wt.reshape({-1}));
    }
  return out.view({B, 1, R, R}) * (r * r);
}

// A set of N strokes; every tensor is B x N (or broadcastable), lengths and positions in UV.
struct Strokes {
  at::Tensor cx, cy;        // centres
  at::Tensor angle;         // direction (radians)
  at::Tensor length;        // length
  at::Tensor amp;           // peak intensity
  at::Tensor wiggle;        // lateral displacement amplitude (UV)
  at::Tensor cycles;        // wiggle periods along the stroke
  at::Tensor phase;         // wiggle phase (radians)
  int fade = 0;             // 0 none, 1 fading in along the stroke, 2 fading out, 3 both ends
  double max_length = 1.0;  // an upper bound of `length` (sets the sampling density)
};

// Draws the strokes with Gaussian cross-section sigma (B x 1 x 1 x 1, UV): peak `amp` where the
// pixels resolve the width; below that the line is widened and dimmed so its mean stays put.
inline at::Tensor draw(const Strokes& s, const at::Tensor& sigma, std::int64_t B, std::int64_t R) {
  const auto o = s.cx.options();
  const std::int64_t K =
      std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(s.max_length * R * 2.0)) + 2, 4, 1024);
  at::Tensor t = (at::arange(K, o) + 0.5) / static_cast<double>(K) - 0.5;  // K samples in [-0.5, 0.5]
  t = t.view({1, 1, K});
  auto e = [B](const at::Tensor& a) { return a.unsqueeze(-1).expand({B, a.size(1), 1}); };
  at::Tensor cx = e(s.cx), cy = e(s.cy), len = e(s.length), ang = e(s.angle);
  at::Tensor dx = at::cos(ang), dy = at::sin(ang);
  at::Tensor lat = e(s.wiggle) * at::sin(2.0 * M_PI * e(s.cycles) * t + e(s.phase));
  at::Tensor x = cx + dx * len * t - dy * lat;
  at::Tensor y = cy + dy * len * t + dx * lat;
  at::Tensor prof;
  switch (s.fade) {
    case 1: prof = t + 0.5; break;
    case 2: prof = 0.5 - t; break;
    case 3: prof = 4.0 * (t + 0.5) * (0.5 - t); break;
    default: prof = at::ones_like(t);
  }
  const double pix = 0.6 / static_cast<double>(R);
  at::Tensor sg = sigma.view({-1, 1, 1});
  // Mass per unit length sqrt(2 pi) sigma amp gives a peak of amp after a blur of sigma.
  at::Tensor w = e(s.amp) * prof * (len / static_cast<double>(K)) * (std::sqrt(2.0 * M_PI) * sg);
  at::Tensor d = splat(x.reshape({B, -1}), y.reshape({B, -1}), w.reshape({B, -1}), B, R);
  at::Tensor sig_eff = at::sqrt(sigma * sigma + pix * pix);
  return ops::gaussian_blur(d, sig_eff);
}

// Strokes are drawn at 256 px at least and area-averaged down to the output resolution, so thin,
// overlapping (clamped) strokes give the same map at every resolution.
inline std::int64_t render_res(std::int64_t R) { return std::max<std::int64_t>(R, 256); }

inline at::Tensor to_res(const at::Tensor& img, std::int64_t R) {
  return img.size(3) == R ? img : at::adaptive_avg_pool2d(img, {R, R});
}

inline at::Tensor rnd(std::int64_t seed, std::int64_t n, const at::TensorOptions& o) {
  return ops::uniform_tensor(seed, {1, n}, o);
}

// Height to a normal map like the `normal` node (DirectX unless opengl).
inline at::Tensor to_normal(const at::Tensor& h, const at::Tensor& intensity, bool opengl) {
  auto [du, dv] = ops::gradient_wrap(h, true);
  at::Tensor s = intensity / 64.0;
  at::Tensor nx = -s * du;
  at::Tensor ny = opengl ? s * dv : -s * dv;
  at::Tensor nz = at::ones_like(nx);
  at::Tensor len = at::sqrt(nx * nx + ny * ny + nz * nz);
  return at::cat({nx / len * 0.5 + 0.5, ny / len * 0.5 + 0.5, nz / len * 0.5 + 0.5, at::ones_like(h)}, 1);
}

// --- scratches_generator(_normal) ----------------------------------------------------------------

// The generic node tests' settings of the scratches generators (NodeType::test_params): every
// stroke parameter away from values where it has no effect; `extra` adds a variant's own.
inline std::map<std::string, ParamValue> scratch_test_params(std::map<std::string, ParamValue> extra = {}) {
  std::map<std::string, ParamValue> p = {{"fade_mode", ParamValue::integer(3)},
                                         {"mask_threshold", ParamValue::real(0.3)},
                                         {"scratches_amount", ParamValue::integer(12)},
                                         {"scratches_scale", ParamValue::real(0.1)},
                                         {"spline_distortion", ParamValue::real(0.3)},
                                         {"spline_distortion_random", ParamValue::real(0.5)},
                                         {"spline_number", ParamValue::integer(12)},
                                         {"spline_rotation", ParamValue::real(0.1)},
                                         {"spline_rotation_random", ParamValue::real(0.3)},
                                         {"spline_scale_random", ParamValue::real(0.4)},
                                         {"spline_width", ParamValue::real(3)},
                                         {"spline_width_random", ParamValue::real(0.5)}};
  p.insert(extra.begin(), extra.end());
  return p;
}

inline std::vector<ParamDef> scratch_params() {
  return {
      def::integer("spline_number", 64, 0, 4096, "Number of long scratches (splines)."),
      def::integer("max_segments_per_spline", 16, 1, 1024,
                   "Accepted for compatibility; strokes are always drawn as smooth curves (no effect)."),
      def::real("spline_rotation", 0.0, -4.0, 4.0, "Direction of the scratches, in turns."),
      def::real("spline_rotation_random", 0.0, 0.0, 1.0, "Random spread of the direction (1: any direction)."),
      def::real("spline_scale", 1.0, 0.0, 4.0, "Length of the scratches (1: a quarter of the tile)."),
      def::real("spline_scale_random", 0.0, 0.0, 1.0, "Random shortening of each scratch (fraction of its length)."),
      def::real("spline_width", 1.0, 0.0, 32.0, "Width of the scratches, in pixels at 256 px."),
      def::real("spline_width_random", 0.0, 0.0, 1.0, "Random variation of each scratch (applied to its intensity)."),
      def::real("spline_distortion", 0.0, 0.0, 1.0, "Lateral waviness of the scratches, in fifths of their length."),
      def::real("spline_distortion_frequency", 0.5, 0.0, 1.0,
                "Number of waves along a scratch (0: half a wave, 1: 4.5 waves)."),
      def::real("spline_distortion_random", 0.0, 0.0, 1.0, "Random reduction of each scratch's waviness."),
      def::integer("fade_mode", 0, 0, 3,
                   "Intensity along a scratch: 0 constant, 1 fading in, 2 fading out, 3 fading at both ends."),
      def::integer("scratches_amount", 0, 0, 8192, "Number of additional short scratches."),
      def::real("scratches_scale", 0.05, 0.0, 1.0, "Length of the additional short scratches (UV)."),
      def::real("mask_threshold", 0.0, 0.0, 1.0,
                "Hides a random fraction of the scratches (each fades out when its random value falls below)."),
      def::randomseed()};
}

// Height of all scratches, B x 1 x R x R, in [0, 1].
inline at::Tensor scratches_height(NodeContext& c) {
  const auto o = c.options();
  const std::int64_t B = c.batch, R = render_res(c.res);
  const std::int64_t n1 = c.i("spline_number"), n2 = c.i("scratches_amount");
  const std::int64_t N = n1 + n2;
  if (N == 0) return at::zeros({B, 1, c.res, c.res}, o);  // (the output resolution, not the drawing one)
  auto col = [&](const char* name) { return c.f(name).view({-1, 1}).expand({B, 1}); };
  const std::int64_t sd = c.seed();
  at::Tensor is_long = (at::arange(N, o) < static_cast<double>(n1)).to(o.dtype()).view({1, N});
  Strokes s;
  s.cx = rnd(sd + 1, N, o).expand({B, N});
  s.cy = rnd(sd + 2, N, o).expand({B, N});
  s.angle = 2.0 * M_PI * (col("spline_rotation") + col("spline_rotation_random") * (rnd(sd + 3, N, o) - 0.5));
  at::Tensor base_len = is_long * (0.25 * col("spline_scale")) + (1.0 - is_long) * col("scratches_scale");
  s.length = base_len * (1.0 - col("spline_scale_random") * rnd(sd + 4, N, o));
  at::Tensor vis = at::clamp((rnd(sd + 5, N, o) - col("mask_threshold")) * 10.0 + 0.5, 0.0, 1.0);
  s.amp = vis * (1.0 - col("spline_width_random") * rnd(sd + 6, N, o));
  s.wiggle = 0.2 * col("spline_distortion") * s.length * (1.0 - col("spline_distortion_random") * rnd(sd + 7, N, o));
  s.cycles = 0.5 + 4.0 * col("spline_distortion_frequency");
  s.phase = 2.0 * M_PI * rnd(sd + 8, N, o);
  s.fade = static_cast<int>(c.i("fade_mode"));
  s.max_length = std::max(0.25 * 4.0 * (n1 > 0 ? 1.0 : 0.0), n2 > 0 ? 1.0 : 0.0);
  s.max_length = std::min(s.max_length, 1.0);
  at::Tensor sigma = c.f4("spline_width") * (0.5 / 256.0);
  return to_res(at::clamp(draw(s, sigma, B, R), 0.0, 1.0), c.res);
}

// --- presets: scratches_1/2, fur_1..4, fibers_1/2 ------------------------------------------------

// A preset stroke field: N strokes (per tiling^2) on a jittered grid.
struct StrokePreset {
  std::int64_t count;   // strokes per tile (times tiling^2)
  double length;        // UV (divided by tiling)
  double len_random;    // fraction
  double angle;         // turns
  double angle_random;  // turns of spread
  double width_px;      // sigma in pixels at 256 (divided by tiling)
  double wiggle;        // fraction of the length
  double cycles;
  int fade;
  double gain;  // intensity
};

inline at::Tensor preset_strokes(NodeContext& c, const StrokePreset& p, std::int64_t tiling,
                                 const at::Tensor& angle_add, const at::Tensor& spread_scale, const at::Tensor& jitter,
                                 const at::Tensor& len_scale, const at::Tensor& width_scale) {
  const auto o = c.options();
  const std::int64_t B = c.batch, R = render_res(c.res);
  const std::int64_t side = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(p.count)))) * tiling);
  const std::int64_t N = side * side;
  const std::int64_t sd = c.seed();
  at::Tensor idx = at::arange(N, o);
  at::Tensor gx = (ops::wrap(idx, static_cast<double>(side)) + 0.5) / static_cast<double>(side);
  at::Tensor gy = (at::floor(idx / static_cast<double>(side)) + 0.5) / static_cast<double>(side);
  Strokes s;
  s.cx = (gx.view({1, N}) + jitter * (rnd(sd + 1, N, o) - 0.5) / static_cast<double>(side)).expand({B, N});
  s.cy = (gy.view({1, N}) + jitter * (rnd(sd + 2, N, o) - 0.5) / static_cast<double>(side)).expand({B, N});
  s.angle =
      (2.0 * M_PI * (p.angle + p.angle_random * spread_scale * (rnd(sd + 3, N, o) - 0.5)) + angle_add).expand({B, N});
  const double tl = static_cast<double>(tiling);
  s.length = (len_scale * (p.length / tl) * (1.0 - p.len_random * rnd(sd + 4, N, o))).expand({B, N});
  s.amp = (p.gain * (0.6 + 0.4 * rnd(sd + 5, N, o))).expand({B, N});
  s.wiggle = p.wiggle * s.length;
  s.cycles = at::full({1, 1}, p.cycles, o);
  s.phase = 2.0 * M_PI * rnd(sd + 6, N, o);
  s.fade = p.fade;
  s.max_length = std::min(1.0, p.length / tl * 4.0);
  at::Tensor sigma = width_scale * (p.width_px / 256.0 / tl);
  return to_res(at::clamp(draw(s, sigma, B, R), 0.0, 1.0), c.res);
}

inline at::Tensor ones4(NodeContext& c) { return at::ones({c.batch, 1, 1, 1}, c.options()); }

inline at::Tensor ones2(NodeContext& c) { return at::ones({c.batch, 1}, c.options()); }

inline NodeType make_plain_strokes(const char* name, const char* doc, StrokePreset p, bool disorder_param,
                                   bool tiling_param) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "Strokes in [0,1], black background.")};
  if (disorder_param)
    t.params.push_back(
        def::real("Disorder", 0.0, 0.0, 100.0, "Random displacement and turn of the strokes (percent)."));
  if (tiling_param)
    t.params.push_back(def::integer("Tiling", 1, 1, 64, "Repeats the pattern across the tile (finer strokes)."));
  t.params.push_back(def::randomseed());
  t.uses_seed = true;
  t.kernel = [p, disorder_param, tiling_param](NodeContext& c) {
    at::Tensor d = disorder_param ? c.f("Disorder").view({-1, 1}) * 0.01 : at::zeros({c.batch, 1}, c.options());
    const std::int64_t tiling = tiling_param ? c.i("Tiling") : 1;
    c.outputs = {preset_strokes(c, p, tiling, d * 0.5, ones2(c) + 2.0 * d, ones2(c) + d, ones2(c), ones4(c))};
  };
  return t;
}

inline NodeType make_fur(const char* name, StrokePreset p, bool disorder) {
  return make_plain_strokes(name,
                            "Fur: dense short strands of nearly one direction, bright at the tips. "
                            "Approximation: many Gaussian-profile line strokes, not Substance's pattern.",
                            p, disorder, false);
}

}  // namespace matgraph::nodes::strokes
