// Substance library patterns, family "extras": mesh_1, polygon_1, weave_1, weave_3, weave_generator,
// alveolus, parquet_1, creased, dirt_gradient, splatter_circular.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

at::Tensor full_res(NodeContext& c, const at::Tensor& x) { return x.expand({c.batch, 1, c.res, c.res}).contiguous(); }

// Fractional part, wrapped into [0, 1).
at::Tensor fract(const at::Tensor& x) { return x - at::floor(x); }

// --- mesh_1 ---------------------------------------------------------------------------------------

NodeType make_mesh_1() {
  NodeType t;
  t.name = "mesh_1";
  t.category = "generator";
  t.doc =
      "Wire mesh: two crossing sets of round wires passing over and under each other. "
      "Approximation: Substance's wire profile is matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Mesh height in [0,1], black holes.")};
  t.params = {def::integer("Tiling", 4, 1, 64, "Mesh cells across the tile."),
              def::boolean("Rotate_45_Degrees", false, "Turns the mesh by 45 degrees (diagonal wires).")};
  t.kernel = [](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const double T = static_cast<double>(c.i("Tiling"));
    at::Tensor a = u * T, b = v * T;
    if (c.b("Rotate_45_Degrees")) {
      at::Tensor a2 = (u + v) * T, b2 = (u - v) * T;
      a = a2;
      b = b2;
    }
    auto wire = [](const at::Tensor& x) {  // round cross-section of width 0.4 cell around x = 0.5
      at::Tensor d = (fract(x) - 0.5) / 0.2;
      return at::sqrt(at::clamp(1.0 - d * d, 0.0, 1.0));
    };
    // Over/under: each wire rises where it passes over the crossing one.
    at::Tensor wa = wire(a) * (0.75 + 0.25 * at::cos(M_PI * (b - 0.5)));
    at::Tensor wb = wire(b) * (0.75 - 0.25 * at::cos(M_PI * (a - 0.5)));
    c.outputs = {full_res(c, at::maximum(wa, wb))};
  };
  return t;
}

// --- polygon_1 --------------------------------------------------------------------------------------

NodeType make_polygon_1() {
  NodeType t;
  t.name = "polygon_1";
  t.category = "generator";
  t.doc =
      "A regular polygon centred in the tile (circumradius 0.45), white on black, or a gradient from its centre to its "
      "edges.";
  t.outputs = {def::output(OutputKindRule::Gray, "Polygon in [0,1].")};
  t.params = {def::integer("Sides", 6, 3, 64, "Number of sides."),
              def::boolean("Gradient", false, "Fill with a gradient: white at the centre, black at the edges."),
              def::boolean("GradientInvert", false, "With Gradient: black at the centre, white at the edges.")};
  t.kernel = [](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const double n = static_cast<double>(c.i("Sides"));
    at::Tensor x = u - 0.5, y = 0.5 - v;
    at::Tensor rho = at::sqrt(x * x + y * y + 1e-12);
    at::Tensor th = at::atan2(x, y);  // a vertex points up
    const double seg = 2.0 * M_PI / n;
    at::Tensor a = th - seg * at::floor(th / seg + 0.5);  // angle from the nearest vertex direction
    // Distance to the centre in units of the polygon's radius in that direction.
    const double apothem = 0.45 * std::cos(M_PI / n);
    at::Tensor edge = apothem / at::cos(seg * 0.5 - at::abs(a));
    at::Tensor q = rho / edge;
    const double aa = 1.0 / (0.45 * 256.0);  // antialiasing width: one pixel at 256 px
    at::Tensor inside = at::clamp((1.0 - q) / aa + 0.5, 0.0, 1.0);
    at::Tensor out = inside;
    if (c.b("Gradient")) out = c.b("GradientInvert") ? at::clamp(q, 0.0, 1.0) * inside : at::clamp(1.0 - q, 0.0, 1.0);
    c.outputs = {full_res(c, out)};
  };
  return t;
}

// --- weaves ------------------------------------------------------------------------------------------

// Height of horizontal (along u) and vertical threads of an T x T cell weave, with the thread across
// each cell given by `top_horizontal(i, j)`. gap: relative space between threads (B x 1 x 1 x 1 or
// double tensors), shape: 0 flat, 1 round.
struct Weave {
  at::Tensor height, opacity, mask_h, mask_v;
};
Weave weave(const at::Tensor& u, const at::Tensor& v, double tx, double ty, const at::Tensor& gap_x,
            const at::Tensor& gap_y, const at::Tensor& shape, int period) {
  at::Tensor a = u * tx, b = v * ty;
  at::Tensor i = at::floor(a), j = at::floor(b);
  at::Tensor fa = a - i, fb = b - j;
  auto cross = [&](const at::Tensor& f, const at::Tensor& gap) {
    at::Tensor d = (2.0 * at::abs(f - 0.5)) / at::clamp(1.0 - gap, 1e-3, 1.0);
    at::Tensor r = at::clamp(1.0 - d * d, 0.0, 1.0);  // round (parabolic) profile
    at::Tensor flat = at::clamp(r * 4.0, 0.0, 1.0);
    return flat + shape * (r - flat);
  };
  at::Tensor ch = cross(fb, gap_y), cv = cross(fa, gap_x);  // horizontal threads vary across v
  // Which thread lies on top in each cell: plain weave for period 2, twill for period 4.
  at::Tensor k = at::remainder(i + j, static_cast<double>(period));
  at::Tensor top_h = (k < period / 2.0).to(u.scalar_type());
  // Threads dip where they pass under the crossing one.
  at::Tensor bh = 0.7 + 0.3 * at::sin(M_PI * fa);
  at::Tensor bv = 0.7 + 0.3 * at::sin(M_PI * fb);
  at::Tensor hh = ch * bh, hv = cv * bv;
  at::Tensor h = top_h * at::maximum(hh, 0.6 * hv) + (1.0 - top_h) * at::maximum(hv, 0.6 * hh);
  at::Tensor oh = (ch > 0).to(u.scalar_type()), ov = (cv > 0).to(u.scalar_type());
  at::Tensor mh = oh * (top_h + (1.0 - top_h) * (1.0 - ov));
  at::Tensor mv = ov * ((1.0 - top_h) + top_h * (1.0 - oh));
  return {h, at::maximum(oh, ov), mh, mv};
}

NodeType make_weave(const char* name, const char* doc, int period) {
  NodeType t;
  t.name = name;
  t.category = "generator";
  t.doc = doc;
  t.outputs = {def::output(OutputKindRule::Gray, "Weave height in [0,1].")};
  t.params = {def::integer("Tiling", 8, 1, 256, "Threads across the tile.")};
  t.kernel = [period](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const double T = static_cast<double>(c.i("Tiling"));
    at::Tensor g = at::full({1, 1, 1, 1}, 0.15, c.options()), s = at::full({1, 1, 1, 1}, 1.0, c.options());
    c.outputs = {full_res(c, weave(u, v, T, T, g, g, s, period).height)};
  };
  return t;
}

NodeType make_weave_1() {
  return make_weave("weave_1",
                    "Plain weave: horizontal and vertical threads alternately over and under. "
                    "Approximation: Substance's thread profile is matched by eye.",
                    2);
}
NodeType make_weave_3() {
  return make_weave("weave_3",
                    "Twill weave: threads pass over two and under two, shifted each row (diagonal ribs). "
                    "Approximation: Substance's thread profile is matched by eye.",
                    4);
}

NodeType make_weave_generator() {
  NodeType t;
  t.name = "weave_generator";
  t.category = "generator";
  t.doc =
      "Plain weave with adjustable thread counts, gaps and profile, with its opacity and the masks of each thread set. "
      "Approximation: Substance's thread profile is matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Weave height in [0,1].", "Height"),
               def::output(OutputKindRule::Gray, "1 on threads, 0 in the gaps.", "Opacity"),
               def::output(OutputKindRule::Gray, "Where the horizontal threads are visible.", "Mask_1"),
               def::output(OutputKindRule::Gray, "Where the vertical threads are visible.", "Mask_2")};
  t.params = {def::integer("tile_x", 8, 1, 128, "Vertical threads across the tile."),
              def::integer("tile_y", 8, 1, 128, "Horizontal threads down the tile."),
              def::vec("gap", {0.2, 0.2}, 0.0, 1.0, "Gap between threads, relative to the thread spacing (x, y)."),
              def::real("shape", 1.0, 0.0, 1.0, "Thread profile: 0 flat, 1 round.")};
  t.kernel = [](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    Weave w = weave(u, v, static_cast<double>(c.i("tile_x")), static_cast<double>(c.i("tile_y")), c.f4("gap", 0),
                    c.f4("gap", 1), c.f4("shape"), 2);
    c.outputs = {full_res(c, w.height), full_res(c, w.opacity), full_res(c, w.mask_h), full_res(c, w.mask_v)};
  };
  return t;
}

// --- alveolus, parquet_1 ------------------------------------------------------------------------------

// Worley f1, f2 (cell units) of one jittered point per cell of an S x S grid, for one batch item.
std::pair<at::Tensor, at::Tensor> worley(std::int64_t S, std::int64_t R, std::int64_t seed, double jitter,
                                         const at::TensorOptions& o) {
  ops::Worley w = ops::worley(R, S, seed, at::full({1, 1}, jitter, o), o);
  return {w.f1, w.f2};
}

NodeType make_alveolus() {
  NodeType t;
  t.name = "alveolus";
  t.category = "generator";
  t.doc =
      "Alveolus: packed round cavities separated by thin walls (bright walls, dark rounded hollows). "
      "Approximation: Worley cells of a jittered grid, matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Height in [0,1].")};
  t.params = {def::integer("Tiling", 4, 1, 64, "Cells across the tile."), def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    auto [f1, f2] = worley(c.i("Tiling"), c.res, c.seed(), 0.6, c.options());
    at::Tensor e = at::clamp((f2 - f1) / 0.6, 0.0, 1.0);  // 0 on the walls
    c.outputs = {full_res(c, 1.0 - at::sqrt(at::clamp(e * (2.0 - e), 0.0, 1.0)) * 0.9)};
  };
  return t;
}

NodeType make_parquet_1() {
  NodeType t;
  t.name = "parquet_1";
  t.category = "generator";
  t.doc =
      "Basket-weave parquet: square cells of three parallel planks, alternating horizontal and vertical, each plank "
      "its own "
      "brightness, with dark joints. Approximation: Substance's layout is matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Parquet in [0,1].")};
  t.params = {def::real("Luminance_Variation", 0.5, 0.0, 1.0, "Random brightness variation between planks."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    // Drawn at 256 px at least and area-averaged down: the thin joints look the same at every resolution.
    const std::int64_t R = std::max<std::int64_t>(c.res, 256);
    auto [u, v] = ops::uv_grid(R, o);
    const double T = 4.0, P = 3.0;
    at::Tensor a = u * T, b = v * T;
    at::Tensor i = at::floor(a), j = at::floor(b);
    at::Tensor horiz = (at::remainder(i + j, 2.0) < 1.0);
    at::Tensor fa = a - i, fb = b - j;
    at::Tensor across = at::where(horiz, fb, fa) * P;  // plank coordinate across the planks
    at::Tensor along = at::where(horiz, fa, fb);
    at::Tensor k = at::floor(across);
    at::Tensor id = ((j * T + i) * P + k).to(at::kLong).reshape({-1});
    at::Tensor lum =
        ops::uniform_tensor(c.seed(), {static_cast<std::int64_t>(T * T * P)}, o).index_select(0, id).view({1, 1, R, R});
    at::Tensor fk = across - k;
    auto joint = [](const at::Tensor& f, double w) { return at::clamp(at::minimum(f, 1.0 - f) / w, 0.0, 1.0); };
    at::Tensor j1 = joint(fk, 0.06) * at::minimum(joint(along, 0.02), joint(at::where(horiz, fb, fa), 0.02));
    at::Tensor grain = 0.04 * at::sin(2.0 * M_PI * (fk * 3.0 + 0.3 * at::sin(2.0 * M_PI * along)));
    at::Tensor base = 0.6 + c.f4("Luminance_Variation") * (lum - 0.5) * 0.7 + grain;
    at::Tensor out = at::clamp(base * j1, 0.0, 1.0).expand({c.batch, 1, R, R});
    if (R != c.res) out = at::adaptive_avg_pool2d(out, {c.res, c.res});
    c.outputs = {out.contiguous()};
  };
  return t;
}

// --- creased, dirt_gradient ---------------------------------------------------------------------------

at::Tensor turned_angles(std::int64_t seed, std::int64_t cells, const at::Tensor& turn, const at::TensorOptions& o) {
  at::Tensor base = ops::uniform_tensor(seed, {1, cells * cells}, o) * (2.0 * M_PI);
  at::Tensor t = ops::uniform_tensor(seed ^ 0x5bd1e995, {1, cells * cells}, o) * (2.0 * M_PI);
  return base + turn.view({-1, 1}) * t;
}

NodeType make_creased() {
  NodeType t;
  t.name = "creased";
  t.category = "generator";
  t.doc =
      "Creased: a crumpled surface of sharp folds (ridged gradient noise), optionally warped by a second noise. "
      "Approximation: Substance's octaves and warp are matched by eye.";
  t.outputs = {def::output(OutputKindRule::Gray, "Creases in [0,1].")};
  t.params = {
      def::integer("scale", 2, 1, 64, "Size of the folds: more, smaller folds."),
      def::real("disorder", 0.0, 0.0, 1.0, "Moves the pattern continuously."),
      def::real("warp_intensity", 0.0, 0.0, 1.0, "Warps the folds by a second noise."),
      def::real("Warp_Intensity", 0.0, 0.0, 1.0, "The same as warp_intensity (older identifier; the two add up)."),
      def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    const std::int64_t cells = 3 * c.i("scale"), sd = c.seed();
    at::Tensor turn = c.f("disorder").view({-1, 1});
    at::Tensor n = ops::perlin(c.res, cells, turned_angles(sd + 11, cells, turn, o), o) +
                   0.5 * ops::perlin(c.res, 2 * cells, turned_angles(sd + 12, 2 * cells, turn, o), o);
    at::Tensor zero = at::zeros({1, 1}, o);
    at::Tensor wx = ops::perlin(c.res, cells, turned_angles(sd + 13, cells, zero, o), o);
    at::Tensor wy = ops::perlin(c.res, cells, turned_angles(sd + 14, cells, zero, o), o);
    auto [u, v] = ops::uv_grid(c.res, o);
    at::Tensor wi = (c.f4("warp_intensity") + c.f4("Warp_Intensity")) * (0.5 / static_cast<double>(cells));
    n = ops::sample_wrap(n.expand({c.batch, 1, c.res, c.res}).contiguous(), u + wi * wx, v + wi * wy);
    c.outputs = {at::clamp(1.0 - at::sqrt(n * n + 1e-4) * 2.0, 0.0, 1.0)};
  };
  return t;
}

NodeType make_dirt_gradient() {
  NodeType t;
  t.name = "dirt_gradient";
  t.category = "generator";
  t.doc =
      "Dirt gradient: a vertical gradient broken up by noise. Approximation: the gradient is periodic "
      "(black at the top and bottom, white in the middle) so that the map tiles.";
  t.outputs = {def::output(OutputKindRule::Gray, "Gradient in [0,1].")};
  t.params = {def::real("disorder", 0.0, 0.0, 1.0, "Moves the noise continuously."), def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    auto [u, v] = ops::uv_grid(c.res, o);
    at::Tensor turn = c.f("disorder").view({-1, 1});
    at::Tensor n = ops::perlin(c.res, 4, turned_angles(c.seed() + 21, 4, turn, o), o) +
                   0.5 * ops::perlin(c.res, 8, turned_angles(c.seed() + 22, 8, turn, o), o) +
                   0.25 * ops::perlin(c.res, 16, turned_angles(c.seed() + 23, 16, turn, o), o);
    at::Tensor g = 0.5 - 0.5 * at::cos(2.0 * M_PI * v);
    c.outputs = {at::clamp(g + 0.6 * n, 0.0, 1.0)};
  };
  return t;
}

// --- splatter_circular ------------------------------------------------------------------------------------

NodeType make_splatter_circular() {
  NodeType t;
  t.name = "splatter_circular";
  t.category = "generator";
  t.doc =
      "Shapes placed evenly on a circle around the centre, optionally facing the centre. "
      "Approximation: every Pattern is drawn as a soft ellipse.";
  t.outputs = {def::output(OutputKindRule::Gray, "Shapes in [0,1].")};
  t.params = {def::integer("Number", 8, 1, 256, "Number of shapes on the circle."),
              def::real("Radius", 0.3, 0.0, 1.0, "Radius of the circle (UV)."),
              def::real("Rotation", 0.0, -4.0, 4.0, "Turns the arrangement, in turns."),
              def::integer("Pattern", 0, 0, 64, "Shape of the pattern (drawn as a soft ellipse whatever its value)."),
              def::vec("PatternSize", {0.1, 0.1}, 0.0, 4.0,
                       "Size of each shape (width along the circle, height across), in UV."),
              def::real("pattern_scale", 1.0, 0.0, 10.0, "Multiplies the size of the shapes."),
              def::real("PatternSize_Random", 0.0, 0.0, 1.0, "Random shrinking of each shape."),
              def::real("Position_Random", 0.0, 0.0, 1.0, "Random displacement of each shape (in tenths of the tile)."),
              def::boolean("CenterOrientation", true, "Turn the shapes to face the centre."),
              def::integer("BlendingMode", 0, 0, 3, "0: maximum of the shapes; otherwise they add up (clamped)."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    const std::int64_t N = c.i("Number");
    auto [u, v] = ops::uv_grid(c.res, o);
    at::Tensor r1 = ops::uniform_tensor(c.seed() + 31, {N}, o), r2 = ops::uniform_tensor(c.seed() + 32, {N}, o);
    at::Tensor r3 = ops::uniform_tensor(c.seed() + 33, {N}, o), r4 = ops::uniform_tensor(c.seed() + 34, {N}, o);
    at::Tensor rot = c.f4("Rotation") * (2.0 * M_PI), rad = c.f4("Radius");
    at::Tensor sc = c.f4("pattern_scale") * 0.5, pr = c.f4("Position_Random") * 0.1, sr = c.f4("PatternSize_Random");
    at::Tensor sw = c.f4("PatternSize", 0), sh = c.f4("PatternSize", 1);
    const bool face = c.b("CenterOrientation"), add = c.i("BlendingMode") != 0;
    at::Tensor out;
    for (std::int64_t k = 0; k < N; ++k) {
      at::Tensor th = rot + 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(N);
      at::Tensor cx = 0.5 + rad * at::sin(th) + pr * (r1[k] - 0.5), cy = 0.5 - rad * at::cos(th) + pr * (r2[k] - 0.5);
      at::Tensor dx = at::remainder(u - cx + 0.5, 1.0) - 0.5, dy = at::remainder(v - cy + 0.5, 1.0) - 0.5;
      at::Tensor a = face ? th : at::zeros_like(th);
      at::Tensor ca = at::cos(a), sa = at::sin(a);
      at::Tensor along = dx * ca + dy * sa, across = -dx * sa + dy * ca;
      at::Tensor s = sc * (1.0 - sr * r3[k]);
      at::Tensor ex = along / at::clamp(sw * s, 1e-4, 1e9), ey = across / at::clamp(sh * s, 1e-4, 1e9);
      at::Tensor d2 = ex * ex + ey * ey;
      at::Tensor shape = at::clamp(1.0 - d2, 0.0, 1.0);
      shape = shape * shape * (0.8 + 0.2 * r4[k]);
      out = !out.defined() ? shape : (add ? out + shape : at::maximum(out, shape));
    }
    c.outputs = {at::clamp(out, 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

// --- tile_sampler ---------------------------------------------------------------------------------------

// Profile of the tile_sampler patterns at shape coordinates (x, y), 1 at the shape's edge.
at::Tensor pattern_profile(std::int64_t pattern, const at::Tensor& x, const at::Tensor& y, const at::Tensor& aa) {
  at::Tensor r2 = x * x + y * y;
  at::Tensor r = at::sqrt(r2 + 1e-12);
  at::Tensor m = at::maximum(at::abs(x), at::abs(y));
  switch (pattern) {
    case 1: return at::clamp((1.0 - m) / aa + 0.5, 0.0, 1.0);                                                  // square
    case 2: return at::clamp((1.0 - r) / aa + 0.5, 0.0, 1.0);                                                  // disc
    case 4: return at::where(r < 1.0, 0.5 + 0.5 * at::cos(M_PI * at::clamp(r, 0.0, 1.0)), at::zeros_like(r));  // bell
    case 5: return at::clamp(at::exp(-4.0 * r2) - std::exp(-4.0), 0.0, 1.0) / (1.0 - std::exp(-4.0));  // gaussian
    case 6: {
      at::Tensor q = at::clamp(1.0 - r, 0.0, 1.0);
      return q * q * q;
    }                                                                       // thorn
    case 7: return at::clamp(1.0 - m, 0.0, 1.0);                            // pyramid
    case 15: return at::clamp(1.0 - r, 0.0, 1.0);                           // cone
    case 16: return at::sqrt(at::clamp(1.0 - r2, 0.0, 1.0) + 1e-6) - 1e-3;  // hemisphere
    default: return at::clamp(1.0 - r2, 0.0, 1.0);                          // paraboloid
  }
}

NodeType make_tile_sampler() {
  NodeType t;
  t.name = "tile_sampler";
  t.category = "generator";
  t.doc =
      "Tile sampler: a grid of shapes with random scale, position and brightness per tile (maximum where they "
      "overlap). "
      "Approximation: only the built-in shapes, no map inputs; unlisted patterns are drawn as paraboloids.";
  t.outputs = {def::output(OutputKindRule::Gray, "Tiles in [0,1].")};
  t.params = {def::integer("x_amount", 4, 1, 64, "Tiles across."),
              def::integer("y_amount", 4, 1, 64, "Tiles down."),
              def::integer("pattern", 3, 0, 32,
                           "Shape: 1 square, 2 disc, 3 paraboloid, 4 bell, 5 gaussian, 6 thorn, 7 pyramid, 15 cone, 16 "
                           "hemisphere; others paraboloid."),
              def::real("scale", 1.0, 0.0, 10.0, "Size of the shapes (1: a shape fills its tile)."),
              def::real("scale_random", 0.0, 0.0, 1.0, "Random shrinking of each shape."),
              def::real("position_random", 0.0, 0.0, 10.0, "Random displacement of each shape, in tiles."),
              def::real("color_random", 0.0, 0.0, 1.0, "Random darkening of each shape."),
              def::real("color_parametrization_multiplier", 1.0, 0.0, 10.0, "Multiplies the brightness of the shapes."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const auto o = c.options();
    const std::int64_t X = c.i("x_amount"), Y = c.i("y_amount"), pat = c.i("pattern"), sd = c.seed();
    auto [u, v] = ops::uv_grid(c.res, o);
    const double fx = static_cast<double>(X), fy = static_cast<double>(Y);
    at::Tensor a = u * fx, b = v * fy;
    at::Tensor ci = at::floor(a), cj = at::floor(b);
    at::Tensor r1 = ops::uniform_tensor(sd + 41, {X * Y}, o) - 0.5, r2 = ops::uniform_tensor(sd + 42, {X * Y}, o) - 0.5;
    at::Tensor r3 = ops::uniform_tensor(sd + 43, {X * Y}, o), r4 = ops::uniform_tensor(sd + 44, {X * Y}, o);
    at::Tensor sc = c.f4("scale") * 0.5, srnd = c.f4("scale_random"), prnd = c.f4("position_random");
    at::Tensor crnd = c.f4("color_random"), mult = c.f4("color_parametrization_multiplier");
    const double aa = 2.0 * static_cast<double>(std::max(X, Y)) / 256.0;  // edge softness: about a pixel at 256 px
    // Shapes displaced by up to one tile can reach a pixel from the neighbouring tiles.
    const int reach = 1;
    at::Tensor out;
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        at::Tensor ni = ci + di, nj = cj + dj;
        at::Tensor idx = (at::remainder(nj, fy) * fx + at::remainder(ni, fx)).to(at::kLong).reshape({-1});
        auto pick = [&](const at::Tensor& r) { return r.index_select(0, idx).view({1, 1, c.res, c.res}); };
        at::Tensor px = ni + 0.5 + prnd * pick(r1), py = nj + 0.5 + prnd * pick(r2);
        at::Tensor s = at::clamp(sc * (1.0 - srnd * pick(r3)), 1e-4, 1e9);
        at::Tensor shape = pattern_profile(pat, (a - px) / s, (b - py) / s, aa / s.detach().clamp_min(0.05));
        at::Tensor lum = at::clamp(mult * (1.0 - crnd * pick(r4)), 0.0, 1.0);
        at::Tensor val = shape * lum;
        out = out.defined() ? at::maximum(out, val) : val;
      }
    c.outputs = {at::clamp(out, 0.0, 1.0).expand({c.batch, 1, c.res, c.res}).contiguous()};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(lib_extras_patterns) {
  registry.add(make_tile_sampler());
  registry.add(make_mesh_1());
  registry.add(make_polygon_1());
  registry.add(make_weave_1());
  registry.add(make_weave_3());
  registry.add(make_weave_generator());
  registry.add(make_alveolus());
  registry.add(make_parquet_1());
  registry.add(make_creased());
  registry.add(make_dirt_gradient());
  registry.add(make_splatter_circular());
}

}  // namespace matgraph
