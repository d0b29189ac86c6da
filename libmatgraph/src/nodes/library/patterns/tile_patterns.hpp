#pragma once
// Shared by the node files `shape.cpp`, `tile_generator.cpp`, `tile_generator_color.cpp` (internal to the nodes area).

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::tile_patterns {

// --- tile_generator ----------------------------------------------------------------------------

inline const std::vector<std::string> kPatterns = {
    "image_input", "square",    "disc",  "paraboloid", "bell",        "gaussian", "thorn",   "pyramid",
    "brick",       "gradation", "waves", "half_bell",  "ridged_bell", "crescent", "capsule", "cone"};

// The pattern's height at tile-local position q (each axis -1..1 across the pattern box).
// d_edge_uv: distance to the box edge in UV, used for antialiased hard edges and bevels.
inline at::Tensor pattern_shape(std::int64_t kind, const at::Tensor& qx, const at::Tensor& qy,
                                const at::Tensor& d_edge_uv, const at::Tensor& r_edge_uv, const at::Tensor& bevel_uv,
                                double px) {
  at::Tensor r = at::sqrt(qx * qx + qy * qy + 1e-12);
  // Antialiased masks: pixel coverage ramps over one pixel centred on the edge.
  at::Tensor inside_r = at::clamp(r_edge_uv / px + 0.5, 0.0, 1.0);
  at::Tensor box = at::clamp(d_edge_uv / px + 0.5, 0.0, 1.0);
  at::Tensor rc = at::clamp(r, 0.0, 1.0);
  switch (kind) {
    case 1: {
      // Square: Pattern_Specific bevels its edges as it does brick's (corpus graphs set it on the
      // default square pattern); with no bevel this is the antialiased box.
      at::Tensor w = at::clamp(bevel_uv, px, 1e9);
      return at::clamp((d_edge_uv + 0.5 * px) / w, 0.0, 1.0);
    }
    case 2: return inside_r;
    case 3: return at::clamp(1.0 - r * r, 0.0, 1.0);
    case 4: return (at::cos(rc * M_PI) + 1.0) * 0.5;
    case 5: return at::exp(-4.0 * r * r) * inside_r;
    case 6: return at::pow(at::clamp(1.0 - r, 0.0, 1.0), 3.0);
    case 7: return at::clamp(1.0 - at::maximum(at::abs(qx), at::abs(qy)), 0.0, 1.0);
    case 8: return at::clamp(d_edge_uv / at::clamp(bevel_uv, px, 1e9), 0.0, 1.0);
    case 9: return box * at::clamp((qx + 1.0) * 0.5, 0.0, 1.0);
    case 10: return box * (0.5 + 0.5 * at::cos(qx * M_PI * 2.0));
    case 11: return at::where(qy <= 0, (at::cos(rc * M_PI) + 1.0) * 0.5, at::clamp(1.0 - at::abs(qx), 0.0, 1.0) * box);
    case 12: return at::clamp(1.0 - at::abs(r * 2.0 - 1.0), 0.0, 1.0) * inside_r;
    case 13: {
      at::Tensor r2 = at::sqrt((qx - 0.35) * (qx - 0.35) + qy * qy + 1e-12);
      return inside_r * at::clamp((r2 - 0.75) * 8.0, 0.0, 1.0);
    }
    case 14: {
      // Rounded box: corners rounded with radius = half the shorter side.
      at::Tensor ax = at::clamp(at::abs(qx) - 0.5, 0.0, 1.0) * 2.0, ay = at::abs(qy);
      return at::clamp((1.0 - at::sqrt(ax * ax + ay * ay + 1e-12)) * 8.0, 0.0, 1.0);
    }
    case 15: return at::clamp(1.0 - r, 0.0, 1.0);
    default: return box;
  }
}

inline const std::vector<std::string> kBlend = {"add", "max", "copy", "add_sub"};

inline const std::vector<std::string> kLegacyBlend = {"add", "max", "copy", "add_sub", "from_BlendingMode"};

inline const std::vector<std::string> kLegacyPatterns = [] {
  std::vector<std::string> p = kPatterns;
  p.push_back("from_Pattern_Type");
  return p;
}();

// The generic node tests' settings of the tile generators (NodeType::test_params): brick
// patterns with every variation on, so that each continuous parameter matters; `extra` adds a
// variant's own.
inline std::map<std::string, ParamValue> tile_generator_test_params(std::map<std::string, ParamValue> extra = {}) {
  std::map<std::string, ParamValue> p = {{"Fixed_Rotation_Random", ParamValue::real(0.4)},
                                         {"Free_Rotation", ParamValue::real(7)},
                                         {"Free_Rotation_Random", ParamValue::real(10)},
                                         {"GlobalOpacity", ParamValue::real(0.9)},
                                         {"Global_Offset", ParamValue::vec({0.013, 0.021})},
                                         {"Interstice", ParamValue::vec({0.1, 0.05, 0.15, 0.05})},
                                         {"Luminance_Variation-Contrast", ParamValue::vec({0.3, 0.2})},
                                         {"Middle_Size", ParamValue::vec({0.1, 0.05})},
                                         {"Offset", ParamValue::real(0.3)},
                                         {"Offset_Random", ParamValue::real(0.1)},
                                         {"Pattern_Specific", ParamValue::vec({0.3, 0})},
                                         {"Pattern_Type", ParamValue::choice(8)},
                                         {"Position_Random", ParamValue::vec({0.8, 0.6})},
                                         {"RandomMask", ParamValue::real(0.3)},
                                         {"ScaleVariation", ParamValue::real(0.2)}};
  p.insert(extra.begin(), extra.end());
  return p;
}

inline NodeType make_tile_generator() {
  NodeType t;
  t.name = "tile_generator";
  t.category = "generator";
  t.doc =
      "Repeats a pattern on an Nb_X x Nb_Y grid, with row offset (bricks), interstice, random size, "
      "position, rotation, luminance and masking per tile, blended by add, max or copy. Approximation: "
      "Substance's sizing modes are reduced to the interstice mode and the random distributions are matgraph's own.";
  t.inputs = {def::input("Pattern_Input", SlotAccept::Gray,
                         "Custom pattern image, stretched over each tile when Pattern_Type is image_input.", false)};
  t.outputs = {def::output(OutputKindRule::Gray, "The tiled patterns on a black background.")};
  t.params = {
      def::integer("Nb_X", 4, 1, 512, "Tiles across."), def::integer("Nb_Y", 4, 1, 512, "Tiles down."),
      def::choice("Pattern_Type", kPatterns, 1, "Shape of every tile."),
      def::real("Scale", 1.0, 0.0, 10.0, "Size of every pattern relative to its cell (after the interstice)."),
      def::vec("Interstice", {0.0, 0.0, 0.0, 0.0}, -32.0, 1.0,
               "Gap between patterns as a fraction of the cell: x, random extra x gap, y, random extra y gap "
               "(negative: overlap)."),
      def::vec("Middle_Size", {0.0, 0.0}, 0.0, 4.0, "Extra width and height of the patterns on odd rows (relative)."),
      def::vec(
          "Pattern_Specific", {0.0, 0.0}, 0.0, 1.0,
          "Shape-specific: first element is the bevel width of square and brick, relative to the pattern's half size."),
      def::real("Offset", 0.0, -10.0, 10.0, "Horizontal shift of every other row, in cells (0.5 for a brick bond)."),
      def::real("Offset_Random", 0.0, 0.0, 1.0, "Random horizontal shift of each row, in cells."),
      def::integer("Offset_Random_Seed", 0, 0, 100000, "Seed of the random row shifts."),
      def::boolean("Vertical_Offset", false, "Shift columns instead of rows (the layout transposed)."),
      def::vec("Global_Offset", {0.0, 0.0}, -1.0, 1.0, "Shift of the whole pattern, in UV."),
      def::vec("Position_Random", {0.0, 0.0}, 0.0, 10.0,
               "Random shift of each tile horizontally and vertically (10: half a cell either way)."),
      def::real("ScaleVariation", 0.0, 0.0, 1.0, "Random shrink of each tile."),
      def::integer("ScaleVariation_Seed", 0, 0, 100000, "Seed of the random shrink."),
      def::real("Free_Rotation", 0.0, -360.0, 360.0, "Rotation of every pattern, in degrees."),
      def::real("Free_Rotation_Random", 0.0, 0.0, 360.0,
                "Random extra rotation of each pattern, up to this many degrees."),
      def::integer("Fixed_Rotation", 0, 0, 3, "Quarter turns of every pattern."),
      def::real("Fixed_Rotation_Random", 0.0, 0.0, 1.0, "Share of the patterns turned by one more quarter turn."),
      def::boolean("QuincunxFlip", false, "Mirror the patterns of odd rows horizontally."),
      def::vec("Luminance_Variation-Contrast", {0.0, 0.0}, 0.0, 4.0,
               "Random darkening of each tile (amount) and the contrast of the random values (0: uniform, 1: mostly "
               "extremes)."),
      def::boolean("LuminanceByNumber", false,
                   "Luminance follows the tile number (first tile dark, last bright) instead of a random value."),
      def::boolean("LuminanceByScaleVariation", false,
                   "Luminance follows the random shrink: smaller tiles are darker."),
      def::real("RandomMask", 0.0, 0.0, 1.0, "Share of the tiles hidden at random."),
      def::boolean("CheckerMask", false, "Hide every other tile in a checker."),
      def::boolean("HorizontalMask", false, "Hide every other row."),
      def::boolean("VerticalMask", false, "Hide every other column."),
      def::choice(
          "BlendingMode", kBlend, 1,
          "How overlapping tiles combine: sum (clamped), maximum, the later tile covers, or add_sub "
          "(Approximation: the fourth mode taken as tiles brighter than mid grey adding, darker ones subtracting)."),
      def::boolean("reverse_rendering_order", false, "Draw the tiles in reverse order (matters for copy)."),
      def::real("GlobalOpacity", 1.0, 0.0, 1.0, "Multiplies every tile's luminance."),
      // Identifiers of older versions of Substance's tile generator (kept so that older graphs import).
      def::integer("x_amount", 0, 0, 512, "Older identifier of Nb_X (0: use Nb_X)."),
      def::integer("y_amount", 0, 0, 512, "Older identifier of Nb_Y (0: use Nb_Y)."),
      def::choice("pattern", kLegacyPatterns, 16,
                  "Older identifier of Pattern_Type (from_Pattern_Type: use Pattern_Type)."),
      def::real("scale", 1.0, 0.0, 10.0, "Older identifier of Scale (the two multiply)."),
      def::vec("interstice", {0.0, 0.0, 0.0, 0.0}, -32.0, 1.0, "Older identifier of Interstice (the two add up)."),
      def::real("position_offset", 0.0, -10.0, 10.0, "Older identifier of Offset (the two add up)."),
      def::real("position_offset_random", 0.0, 0.0, 1.0, "Older identifier of Offset_Random (the two add up)."),
      def::integer("offset_random_seed", 0, 0, 100000, "Older identifier of Offset_Random_Seed (the two add up)."),
      def::vec("position_random", {0.0, 0.0}, 0.0, 1.0,
               "Older Position_Random, in cells (1 here is 10 there; the two add up)."),
      def::real("luminance_random", 0.0, 0.0, 1.0,
                "Older identifier of the luminance variation amount (the two add up)."),
      def::vec("pattern_specific", {0.0, 0.0}, 0.0, 1.0, "Older identifier of Pattern_Specific (the two add up)."),
      def::real("scale_random", 0.0, 0.0, 1.0, "Older identifier of ScaleVariation (the two add up)."),
      def::integer("scale_random_Seed", 0, 0, 100000, "Older identifier of ScaleVariation_Seed (the two add up)."),
      def::real("random_mask", 0.0, 0.0, 1.0, "Older identifier of RandomMask (the two add up)."),
      def::choice("blending_mode", kLegacyBlend, 4,
                  "Older identifier of BlendingMode (from_BlendingMode: use BlendingMode)."),
      def::boolean("vertical_offset", false, "Older identifier of Vertical_Offset (either turns it on)."),
      def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    const bool vertical = c.i("Vertical_Offset") != 0 || c.i("vertical_offset") != 0;
    const std::int64_t nbx = c.i("x_amount") > 0 ? c.i("x_amount") : c.i("Nb_X");
    const std::int64_t nby = c.i("y_amount") > 0 ? c.i("y_amount") : c.i("Nb_Y");
    // With Vertical_Offset the layout is built transposed (rows become columns) and transposed back.
    const std::int64_t nx = vertical ? nby : nbx, ny = vertical ? nbx : nby;
    const std::int64_t kind = c.i("pattern") < 16 ? c.i("pattern") : c.i("Pattern_Type");
    const std::int64_t R = c.res, B = c.batch;
    const auto o = c.options();
    const double px = 1.0 / static_cast<double>(R), fnx = static_cast<double>(nx), fny = static_cast<double>(ny);
    const std::int64_t n = nx * ny, seed = c.seed();
    // A parameter with its older identifier added (both B x width).
    auto both = [&](const std::string& name, const std::string& old, double old_factor = 1.0) {
      return c.f(name) + c.f(old) * old_factor;
    };
    auto comp = [&](const std::string& name, int i) {
      const int j = vertical ? (i ^ 1) : i;
      at::Tensor v = c.f(name);
      if (name == "Position_Random") v = both(name, "position_random", 10.0);
      return v.narrow(1, j, 1);
    };
    auto table = [&](std::int64_t s, std::int64_t count) { return ops::uniform_tensor(s, {1, count}, o); };
    at::Tensor rnd_x = table(seed, n) - 0.5, rnd_y = table(seed + 1, n) - 0.5;
    at::Tensor rnd_s = table(seed + 2 + (c.i("ScaleVariation_Seed") + c.i("scale_random_Seed")) * 7919, n),
               rnd_l = table(seed + 3, n);
    at::Tensor rnd_rot = table(seed + 4, n), rnd_mask = table(seed + 5, n), rnd_q = table(seed + 6, n);
    at::Tensor rnd_row = table(seed + 7 + (c.i("Offset_Random_Seed") + c.i("offset_random_seed")) * 7919, ny);
    at::Tensor rnd_gx = table(seed + 8, n), rnd_gy = table(seed + 9, n);
    at::Tensor number = (at::arange(n, o) / static_cast<double>(std::max<std::int64_t>(n - 1, 1))).view({1, n});

    auto [u0, v0] = ops::uv_grid(R, o);
    at::Tensor u = vertical ? v0 : u0, v = vertical ? u0 : v0;
    at::Tensor gox = comp("Global_Offset", 0), goy = comp("Global_Offset", 1);                    // (B, 1)
    at::Tensor X = (u.reshape({1, R * R}) - gox) * fnx, Y = (v.reshape({1, R * R}) - goy) * fny;  // (B, RR)
    at::Tensor row0 = at::floor(Y);
    at::Tensor offset = both("Offset", "position_offset").view({-1, 1}),
               offr = both("Offset_Random", "position_offset_random").view({-1, 1});
    at::Tensor pr_x = comp("Position_Random", 0) * 0.1, pr_y = comp("Position_Random", 1) * 0.1;
    at::Tensor scale = (c.f("Scale") * c.f("scale")).view({-1, 1});
    at::Tensor inter = both("Interstice", "interstice");
    const int ix = vertical ? 2 : 0, iy = vertical ? 0 : 2;
    at::Tensor gap_x = inter.narrow(1, ix, 1), gap_xr = inter.narrow(1, ix + 1, 1);
    at::Tensor gap_y = inter.narrow(1, iy, 1), gap_yr = inter.narrow(1, iy + 1, 1);
    at::Tensor mid_x = comp("Middle_Size", 0), mid_y = comp("Middle_Size", 1);
    at::Tensor srand = both("ScaleVariation", "scale_random").view({-1, 1});
    at::Tensor lum_amt = c.f("Luminance_Variation-Contrast").narrow(1, 0, 1) + c.f("luminance_random").view({-1, 1}),
               lum_con = c.f("Luminance_Variation-Contrast").narrow(1, 1, 1);
    at::Tensor bevel = both("Pattern_Specific", "pattern_specific").narrow(1, 0, 1);
    const double rot_sign = vertical ? -1.0 : 1.0;
    at::Tensor rot = (c.f("Free_Rotation").view({-1, 1}) + 90.0 * static_cast<double>(c.i("Fixed_Rotation"))) *
                     (rot_sign * M_PI / 180.0);
    at::Tensor rot_r = c.f("Free_Rotation_Random").view({-1, 1}) * (rot_sign * M_PI / 180.0);
    at::Tensor frr = c.f("Fixed_Rotation_Random").view({-1, 1}),
               rmask = both("RandomMask", "random_mask").view({-1, 1});
    at::Tensor opacity = c.f("GlobalOpacity").view({-1, 1});
    const bool flip = c.i("QuincunxFlip") != 0, by_number = c.i("LuminanceByNumber") != 0;
    const bool by_scale = c.i("LuminanceByScaleVariation") != 0, checker = c.i("CheckerMask") != 0;
    const bool hmask = c.i(vertical ? "VerticalMask" : "HorizontalMask") != 0,
               vmask = c.i(vertical ? "HorizontalMask" : "VerticalMask") != 0;
    const std::int64_t mode = c.i("blending_mode") < 4 ? c.i("blending_mode") : c.i("BlendingMode");
    const bool turn_random = at::max(frr).item<double>() > 0.0;

    // How far (in cells) a pattern can reach from its cell's centre decides how many neighbours to visit.
    auto maxv = [](const at::Tensor& x) { return at::max(x).item<double>(); };
    const double half = 0.5 * maxv(scale) *
                        std::max((1.0 + maxv(-gap_x) + std::max(maxv(-gap_xr), 0.0)) * (1.0 + maxv(mid_x)),
                                 (1.0 + maxv(-gap_y) + std::max(maxv(-gap_yr), 0.0)) * (1.0 + maxv(mid_y)));
    // (rot_r is negative with Vertical_Offset: the layout is transposed, the rotation mirrored.)
    const bool rotated = maxv(at::abs(rot)) > 0.0 || maxv(at::abs(rot_r)) > 0.0 || turn_random;
    const double aspect = std::max(fnx / fny, fny / fnx);
    const double reach =
        half * (rotated ? std::sqrt(2.0) * aspect : 1.0) + 0.5 * std::max(maxv(pr_x), maxv(pr_y)) + maxv(offr);
    const int span = std::min(4, static_cast<int>(std::ceil(std::max(reach - 0.5, 0.0) - 1e-9)));

    // Every tile is zero outside its pattern box grown by half a pixel (each shape, its antialiased
    // edge and the copy mode's cover; the disc-like shapes' edges, antialiased along the radius,
    // reach further along the longer side, by the factor `grow` below), so at each neighbour
    // offset only the pixels the tile there can reach are evaluated: a cheap, gradient-free pass
    // over the tile geometry finds them, the pattern math runs on that subset (B x P), and the
    // results go back into the image. Exact: the pixels left out would add zero (or keep `out` as
    // it is) with zero gradient.
    const bool radial_edge = kind == 2 || kind == 5 || kind == 12 || kind == 13;
    // The geometry of the tile at neighbour offset (dr, dc) of each pixel given (X, Y and row0 for
    // all pixels or a subset of P): its row and column, the pixel's offset from the pattern centre
    // (UV) and the pattern's half sizes (UV).
    struct TileAt {
      at::Tensor row, rowi, odd, col, coli, idx, rs, dx, dy, hxu, hyu;
    };
    auto tile_at = [&](const at::Tensor& Xs, const at::Tensor& Ys, const at::Tensor& rows, int dr, int dc) {
      const std::int64_t P = Xs.size(1);
      TileAt t;
      t.row = rows + dr;
      t.rowi = ops::wrap(t.row, fny);
      t.odd = ops::wrap(t.row, 2.0);
      at::Tensor rr = rnd_row.expand({B, ny}).gather(1, t.rowi.to(at::kLong).expand({B, P}));
      at::Tensor xs = Xs - (t.odd * offset + offr * rr);  // (B, P)
      t.col = at::floor(xs) + dc;
      t.coli = ops::wrap(t.col, fnx);
      t.idx = (t.rowi * fnx + t.coli).to(at::kLong).expand({B, P});
      auto pick = [&](const at::Tensor& tab) { return tab.expand({B, n}).gather(1, t.idx); };
      t.rs = pick(rnd_s);
      at::Tensor shrink = scale * (1.0 - srand * t.rs);
      at::Tensor hx = 0.5 * at::clamp(1.0 - gap_x - gap_xr * pick(rnd_gx), 0.0, 1e9) * (1.0 + mid_x * t.odd) * shrink;
      at::Tensor hy = 0.5 * at::clamp(1.0 - gap_y - gap_yr * pick(rnd_gy), 0.0, 1e9) * (1.0 + mid_y * t.odd) * shrink;
      t.dx = (xs - t.col - 0.5 - pr_x * pick(rnd_x)) / fnx;
      t.dy = (Ys - t.row - 0.5 - pr_y * pick(rnd_y)) / fny;
      t.hxu = at::clamp(hx / fnx, 1e-6, 1e9);
      t.hyu = at::clamp(hy / fny, 1e-6, 1e9);
      return t;
    };
    // The pixels (flat indices, or undefined for all of them) the tile at offset (dr, dc) may reach.
    auto reached = [&](int dr, int dc) -> std::pair<bool, at::Tensor> {
      at::NoGradGuard no_grad;
      const TileAt t = tile_at(X, Y, row0, dr, dc);
      at::Tensor grow = radial_edge ? 1.0 + 0.5 * px / at::minimum(t.hxu, t.hyu) : at::ones_like(t.hxu);
      const double margin = 1.01 * px;
      at::Tensor hit =
          rotated ? at::sqrt(t.dx * t.dx + t.dy * t.dy) <= at::sqrt(t.hxu * t.hxu + t.hyu * t.hyu) * grow + margin
                  : (at::abs(t.dx) <= t.hxu * grow + margin) & (at::abs(t.dy) <= t.hyu * grow + margin);
      hit = hit.any(0);
      const std::int64_t count = hit.sum().item<std::int64_t>();
      if (count == 0) return {false, at::Tensor()};
      if (count > (R * R * 3) / 4) return {true, at::Tensor()};  // most pixels: no subset
      return {true, at::nonzero(hit).view({count})};
    };
    auto subset = [](const at::Tensor& t, const at::Tensor& pix) { return pix.defined() ? t.index_select(1, pix) : t; };

    at::Tensor out = at::zeros({B, R * R}, o);
    std::vector<std::pair<int, int>> order;
    for (int dr = -span; dr <= span; ++dr)
      for (int dc = -span; dc <= span; ++dc) order.emplace_back(dr, dc);
    if (c.i("reverse_rendering_order") != 0) std::reverse(order.begin(), order.end());
    for (const auto& [dr, dc] : order) {
      auto [any, pix] = reached(dr, dc);
      if (!any) continue;
      const std::int64_t P = pix.defined() ? pix.size(0) : R * R;
      const TileAt t = tile_at(subset(X, pix), subset(Y, pix), subset(row0, pix), dr, dc);
      const at::Tensor &odd = t.odd, &rs = t.rs, &dx = t.dx, &dy = t.dy, &hxu = t.hxu, &hyu = t.hyu;
      auto pick = [&](const at::Tensor& tab) { return tab.expand({B, n}).gather(1, t.idx); };
      at::Tensor theta = rot + rot_r * pick(rnd_rot);
      auto shape_at = [&](const at::Tensor& th) {
        at::Tensor cs = at::cos(th), sn = at::sin(th);
        at::Tensor rx = cs * dx + sn * dy, ry = cs * dy - sn * dx;
        if (flip) rx = rx * (1.0 - 2.0 * odd);
        at::Tensor qx = rx / hxu, qy = ry / hyu;
        at::Tensor d_edge = at::minimum(hxu - at::abs(rx), hyu - at::abs(ry));
        at::Tensor rmin = at::minimum(hxu, hyu);
        at::Tensor r_edge = (1.0 - at::sqrt(qx * qx + qy * qy + 1e-12)) * rmin;
        at::Tensor box = at::clamp(d_edge / px + 0.5, 0.0, 1.0);
        at::Tensor s;
        if (kind == 0) {
          if (c.has(0)) {
            at::Tensor su = ((qx + 1.0) * 0.5).view({B, 1, 1, P}), sv = ((qy + 1.0) * 0.5).view({B, 1, 1, P});
            s = ops::sample_wrap(c.in(0), su, sv).view({B, P}) * box;
          } else {
            s = box;
          }
        } else {
          s = pattern_shape(kind, qx, qy, d_edge, r_edge, bevel * rmin, px);
        }
        return std::make_pair(s, box);
      };
      auto [shape, cover] = shape_at(theta);
      if (turn_random) {
        at::Tensor w = ops::soft_pick(frr, pick(rnd_q));
        auto [s2, c2] = shape_at(theta + rot_sign * M_PI * 0.5);
        shape = ops::mix(shape, s2, w);
        cover = ops::mix(cover, c2, w);
      }
      // Luminance: random (with contrast), by tile number, or by the random shrink.
      at::Tensor lr = by_number ? pick(number) : by_scale ? 1.0 - rs : pick(rnd_l);
      lr = at::clamp((lr - 0.5) * (1.0 + 4.0 * lum_con) + 0.5, 0.0, 1.0);
      at::Tensor keep = 1.0 - ops::soft_pick(rmask, pick(rnd_mask));
      at::Tensor colp = ops::wrap(t.coli, 2.0), rowp = ops::wrap(t.rowi, 2.0);
      if (checker) keep = keep * (1.0 - ops::wrap(colp + rowp, 2.0));
      if (hmask) keep = keep * (1.0 - rowp);
      if (vmask) keep = keep * (1.0 - colp);
      at::Tensor lum = (1.0 - lum_amt * lr) * opacity;
      at::Tensor val = shape * lum * keep;
      at::Tensor prev = subset(out, pix), next;
      if (mode == 0) {
        next = prev + val;
      } else if (mode == 3) {
        next = prev + (2.0 * lum - 1.0) * shape * keep;  // bright tiles add, dark ones subtract
      } else if (mode == 2) {
        at::Tensor a = cover * keep;
        next = prev * (1.0 - a) + shape * lum * a;
      } else {
        next = at::maximum(prev, val);
      }
      if (!pix.defined()) {
        out = next.expand({B, R * R});
        continue;
      }
      // Back into the image: one-dimensional index_copy (its backward is a plain gather).
      at::Tensor flat = (pix.view({1, P}) + at::arange(B, pix.options()).view({B, 1}) * (R * R)).view({B * P});
      out = out.expand({B, R * R})
                .reshape({B * R * R})
                .index_copy(0, flat, next.expand({B, P}).reshape({B * P}))
                .view({B, R * R});
    }
    at::Tensor img = at::clamp(out, 0.0, 1.0).view({B, 1, R, R});
    if (vertical) img = img.transpose(2, 3).contiguous();
    c.outputs = {img};
  };
  return t;
}

}  // namespace matgraph::nodes::tile_patterns
