// Substance library filter nodes: blur_hq(_grayscale), safe_transform(_grayscale), slope_blur_grayscale
// (+ slope_blur, slope_blur_grayscale_2), mosaic_grayscale, non_uniform_blur_grayscale, edge_detect,
// highpass_grayscale, vector_warp_grayscale, vector_morph_grayscale.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// Lengths given in pixels of a 256 px map, as UV.
at::Tensor px256(const at::Tensor& x) { return x / 256.0; }

NodeType make_blur_hq(bool color) {
  NodeType t;
  t.name = color ? "blur_hq" : "blur_hq_grayscale";
  t.category = "filter";
  t.doc =
      "High-quality blur with wrap-around; Intensity is the blur radius (about two standard deviations) in pixels "
      "of a 256 px map. Approximation: an exact Gaussian where Substance sums directional blurs.";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to blur.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Blurred image.")};
  t.params = {def::real("Intensity", 10.0, 0.0, 128.0, "Blur radius in pixels at 256 px."),
              def::choice("Quality", {"low", "high"}, 0, "Accepted for compatibility: the blur is always exact.")};
  t.kernel = [](NodeContext& c) { c.outputs = {ops::gaussian_blur(c.in(0), px256(c.f4("Intensity")) * 0.5)}; };
  return t;
}

// Samples img at M (x - 0.5 - off) + 0.5 with M = [[a, -b], [b, a]] (all B x 1 x 1 x 1 tensors).
at::Tensor sample_rot(const at::Tensor& img, const at::Tensor& a, const at::Tensor& b, const at::Tensor& ox,
                      const at::Tensor& oy, std::int64_t res) {
  auto [u, v] = ops::uv_grid(res, img.options());
  at::Tensor x = u - 0.5 - ox, y = v - 0.5 - oy;
  return ops::sample_wrap(img, a * x - b * y + 0.5, b * x + a * y + 0.5);
}

NodeType make_safe_transform(bool color) {
  NodeType t;
  t.name = color ? "safe_transform" : "safe_transform_grayscale";
  t.category = "filter";
  t.doc =
      "Tiles, rotates and offsets the image so that the result still tiles. With tile_safe_rotation the rotation "
      "is snapped to integer sampling matrices (tile steps per quarter turn, which may change the scale a little); "
      "between two steps the two neighbouring matrices are cross-faded (Approximation: Substance snaps without "
      "fading). Without it the rotation is exact (and the result tiles only at quarter turns).";
  t.inputs = {def::input("input", color ? SlotAccept::Color : SlotAccept::Gray, "Image to transform.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Transformed image.")};
  t.params = {def::integer("tile", 1, 1, 64, "Number of repetitions across the tile."),
              def::boolean("tile_safe_rotation", true, "Snap the rotation to angles that keep the result tiling."),
              def::vec("offset", {0, 0}, -16.0, 16.0, "Translation of the result in UV."),
              def::choice("offset_mode", {"manual", "random"}, 0, "random adds a seeded random offset to `offset`."),
              def::real("rotation", 0.0, -4.0, 4.0, "Rotation in turns."),
              def::choice("mipmapmode", {"auto", "manual"}, 0,
                          "auto: prefilter the input by the tiling factor; manual: by mipmaplevel."),
              def::integer("mipmaplevel", 0, 0, 12,
                           "manual mipmapmode: blur the input as mip level N would (2^N pixels at 512 px)."),
              def::randomseed()};
  t.uses_seed = true;
  t.kernel = [](NodeContext& c) {
    at::Tensor img = c.in(0);
    const double n = static_cast<double>(c.i("tile"));
    double sigma = 0.0;
    if (c.i("mipmapmode") == 1) {
      sigma = 0.5 * (std::pow(2.0, static_cast<double>(c.i("mipmaplevel"))) - 1.0) / 512.0;
    } else if (n > 1.5) {
      sigma = 0.5 * (n - 1.0) / static_cast<double>(c.res);
    }
    if (sigma > 0) img = ops::gaussian_blur(img, at::full({c.batch, 1, 1, 1}, sigma, c.options()));
    at::Tensor off = c.f("offset");
    at::Tensor ox = off.select(1, 0).view({c.batch, 1, 1, 1}), oy = off.select(1, 1).view({c.batch, 1, 1, 1});
    if (c.i("offset_mode") == 1) {
      at::Tensor r = ops::uniform_tensor(c.seed(), {1, 2}, c.options());
      ox = ox + r.select(1, 0).view({1, 1, 1, 1});
      oy = oy + r.select(1, 1).view({1, 1, 1, 1});
    }
    at::Tensor rot = c.f4("rotation");
    if (!c.b("tile_safe_rotation")) {
      at::Tensor th = rot * kTwoPi;
      c.outputs = {sample_rot(img, n * at::cos(th), n * at::sin(th), ox, oy, c.res)};
      return;
    }
    // Steps of a quarter turn / tile; each step's matrix is the rounded n (cos, sin) (an integer matrix tiles).
    const double steps = 4.0 * n;
    at::Tensor s = rot * steps;
    at::Tensor k0 = at::floor(s.detach()), w = s - k0;
    auto mat = [&](const at::Tensor& k) {
      at::Tensor th = k * (kTwoPi / steps);
      return std::make_pair(at::round(n * at::cos(th)), at::round(n * at::sin(th)));
    };
    auto [a0, b0] = mat(k0);
    auto [a1, b1] = mat(k0 + 1.0);
    at::Tensor o0 = sample_rot(img, a0, b0, ox, oy, c.res), o1 = sample_rot(img, a1, b1, ox, oy, c.res);
    c.outputs = {ops::mix(o0, o1, w)};
  };
  return t;
}

// Slope blur family. mode: Substance's ids, 5 = max, 6 = min, anything else = blur.
NodeType make_slope_blur(const std::string& name, bool color) {
  NodeType t;
  t.name = name;
  t.category = "filter";
  t.doc =
      "Blurs Source along the slope of Effect: Samples taps on a straight segment from each pixel down the "
      "Effect gradient, Intensity x gradient / 16 UV long, averaged (blur) or reduced by max or min. "
      "Approximation: Substance's exact tap spacing and intensity scale differ.";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to blur."),
              def::input("Effect", SlotAccept::Gray, "Grayscale map whose slope drives the blur.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Blurred image.")};
  t.params = {def::integer("Samples", 8, 1, 64, "Number of taps."),
              def::choice("mode", {"blur", "blur_1", "blur_2", "blur_3", "blur_4", "max", "min"}, 0,
                          "Reduction of the taps: Substance's ids, 5 max (lighten), 6 min (darken), others blur."),
              def::real("Intensity", 0.1, 0.0, 64.0, "Length of the blur per unit of Effect slope (x 1/16 UV).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor src = c.in(0);
    auto [gu, gv] = ops::gradient_wrap(c.in(1));
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const std::int64_t N = std::max<std::int64_t>(1, c.i("Samples"));
    const std::int64_t mode = c.i("mode");
    at::Tensor len = c.f4("Intensity") / 16.0;
    at::Tensor acc;
    for (std::int64_t i = 1; i <= N; ++i) {
      at::Tensor tt = len * (static_cast<double>(i) / static_cast<double>(N));
      at::Tensor s = ops::sample_wrap(src, u - gu * tt, v - gv * tt);
      if (!acc.defined()) acc = s;
      else if (mode == 5) acc = at::maximum(acc, s);
      else if (mode == 6) acc = at::minimum(acc, s);
      else acc = acc + s;
    }
    if (mode != 5 && mode != 6) acc = acc / static_cast<double>(N);
    c.outputs = {acc};
  };
  return t;
}

NodeType make_mosaic() {
  NodeType t;
  t.name = "mosaic_grayscale";
  t.category = "filter";
  t.doc =
      "Warps Source by following the slope of Effect: Samples steps, each moving the sampling point down the "
      "Effect gradient at the current point by Intensity x gradient / (16 Samples) UV. Approximation of Substance's "
      "mosaic.";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Image to warp."),
              def::input("Effect", SlotAccept::Gray, "Grayscale map whose slope drives the warp.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Warped image.")};
  t.params = {def::integer("Samples", 8, 1, 64, "Number of steps."),
              def::real("Intensity", 0.5, 0.0, 64.0, "Total travel per unit of Effect slope (x 1/16 UV).")};
  t.kernel = [](NodeContext& c) {
    auto [gu, gv] = ops::gradient_wrap(c.in(1));
    at::Tensor g = at::cat({gu, gv}, 1);
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const std::int64_t N = std::max<std::int64_t>(1, c.i("Samples"));
    at::Tensor step = c.f4("Intensity") / (16.0 * static_cast<double>(N));
    at::Tensor pu = u.expand({c.batch, 1, c.res, c.res}), pv = v.expand({c.batch, 1, c.res, c.res});
    for (std::int64_t i = 0; i < N; ++i) {
      at::Tensor gs = ops::sample_wrap(g, pu, pv);
      pu = pu - gs.narrow(1, 0, 1) * step;
      pv = pv - gs.narrow(1, 1, 1) * step;
    }
    c.outputs = {ops::sample_wrap(c.in(0), pu, pv)};
  };
  return t;
}

NodeType make_non_uniform_blur() {
  NodeType t;
  t.name = "non_uniform_blur_grayscale";
  t.category = "filter";
  t.doc =
      "Blur whose radius varies per pixel with Effect (black: sharp, white: Intensity pixels at 256 px). "
      "Anisotropy stretches the kernel along Angle, Asymmetry shifts it along Angle. Approximation: six exact "
      "(anisotropic Gaussian) blur levels interpolated per pixel; Samples and Blades (the bokeh shape) are accepted "
      "but do not change the result.";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Image to blur."),
              def::input("Effect", SlotAccept::Gray, "Grayscale map of the blur amount.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Blurred image.")};
  t.params = {
      def::real("Intensity", 0.2, 0.0, 64.0, "Largest blur radius (two standard deviations), pixels at 256 px."),
      def::real("Anisotropy", 0.0, 0.0, 1.0, "0: round kernel; 1: a line along Angle."),
      def::real("Asymmetry", 0.0, 0.0, 1.0, "Shift of the kernel along Angle, in kernel radii."),
      def::real("Angle", 0.0, 0.0, 1.0, "Direction of anisotropy and asymmetry, in turns."),
      def::integer("Samples", 4, 1, 16, "Accepted for compatibility (quality of Substance's sampling)."),
      def::integer("Blades", 5, 1, 9, "Accepted for compatibility (bokeh polygon of Substance's kernel).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor src = c.in(0), eff = at::clamp(c.in(1), 0.0, 1.0);
    auto [kx, ky] = ops::fft_freqs(c.res, c.res, c.options());
    at::Tensor th = c.f4("Angle") * kTwoPi;
    at::Tensor kp = kx * at::cos(th) + ky * at::sin(th), kq = ky * at::cos(th) - kx * at::sin(th);
    at::Tensor perp = 1.0 - c.f4("Anisotropy");
    at::Tensor q2 = kp * kp + perp * perp * kq * kq;
    at::Tensor rmax = px256(c.f4("Intensity"));
    at::Tensor asym = c.f4("Asymmetry");
    constexpr int K = 6;
    at::Tensor spec = at::fft_rfft2(src);
    at::Tensor e = eff * static_cast<double>(K - 1);
    at::Tensor out = at::zeros_like(src);
    for (int k = 0; k < K; ++k) {
      at::Tensor r = rmax * (static_cast<double>(k) / (K - 1));  // radius in UV
      at::Tensor sigma = r * 0.5;
      at::Tensor gauss = at::exp(-2.0 * M_PI * M_PI * sigma * sigma * q2);
      at::Tensor phase = -kTwoPi * kp * (asym * sigma);
      at::Tensor level = at::fft_irfft2(spec * at::complex(gauss * at::cos(phase), gauss * at::sin(phase)),
                                        std::vector<std::int64_t>{c.res, c.res});
      if (level.scalar_type() != src.scalar_type()) level = level.to(src.scalar_type());
      at::Tensor w = at::clamp(1.0 - at::abs(e - static_cast<double>(k)), 0.0, 1.0);
      out = out + level * w;
    }
    c.outputs = {out};
  };
  return t;
}

NodeType make_edge_detect() {
  NodeType t;
  t.name = "edge_detect";
  t.category = "filter";
  t.doc =
      "White lines along the contours of the input's shapes: the slope of the input (contrasted by tolerance) "
      "blurred over edge_width pixels at 256 px, normalized so that a hard step gives 1, then softened by "
      "edge_roundness. Approximation of Substance's distance-based edges.";
  t.inputs = {def::input("input", SlotAccept::Gray, "Grayscale shapes.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Edge mask in [0,1].")};
  t.params = {def::real("edge_width", 2.0, 0.0, 16.0, "Width of the edges, pixels at 256 px."),
              def::real("edge_roundness", 0.0, 0.0, 16.0, "Softening of the edges, pixels at 256 px."),
              def::real("tolerance", 0.0, 0.0, 1.0,
                        "Contrast applied to the input first: higher finds edges in soft gradients."),
              def::boolean("invert", false, "Black edges on white.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor k = 1.0 / (1.0 - 0.95 * at::clamp(c.f4("tolerance"), 0.0, 1.0));
    at::Tensor x = at::clamp((c.in(0) - 0.5) * k + 0.5, 0.0, 1.0);
    at::Tensor sigma = at::clamp(px256(c.f4("edge_width")) * 0.5, 0.5 / 256.0, 1.0);
    at::Tensor b = ops::gaussian_blur(x, sigma);
    auto [gu, gv] = ops::gradient_wrap(b);
    // A unit step blurred by sigma peaks at 1 / (sqrt(2 pi) sigma); the pixel grid and the central difference
    // widen the blur by about (5/12) h^2 in variance, so normalize by that effective width.
    const double h = 1.0 / static_cast<double>(c.res);
    at::Tensor g =
        at::sqrt(gu * gu + gv * gv + 1e-12) * at::sqrt(sigma * sigma + (5.0 / 12.0) * h * h) * std::sqrt(kTwoPi);
    at::Tensor rs = px256(c.f4("edge_roundness")) * 0.5;
    at::Tensor soft = ops::gaussian_blur(g, rs) * (1.0 + rs / sigma);
    at::Tensor out = at::clamp(soft, 0.0, 1.0);
    c.outputs = {c.b("invert") ? 1.0 - out : out};
  };
  return t;
}

NodeType make_highpass() {
  NodeType t;
  t.name = "highpass_grayscale";
  t.category = "filter";
  t.doc =
      "Keeps the detail finer than Radius: 0.5 + input - blur(input), clamped to [0,1]; the blur is Gaussian, "
      "Radius pixels at 256 px (two standard deviations).";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "High-passed image around mid grey.")};
  t.params = {def::real("Radius", 6.0, 0.0, 64.0, "Blur radius in pixels at 256 px.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    c.outputs = {at::clamp(x - ops::gaussian_blur(x, px256(c.f4("Radius")) * 0.5) + 0.5, 0.0, 1.0)};
  };
  return t;
}

// Decodes a vector map (R, G in [0,1] -> [-1,1]); OpenGL maps flip green.
std::pair<at::Tensor, at::Tensor> decode_vectors(const at::Tensor& m, bool opengl) {
  at::Tensor du = m.narrow(1, 0, 1) * 2.0 - 1.0;
  at::Tensor dv = m.narrow(1, 1, 1) * 2.0 - 1.0;
  return {du, opengl ? -dv : dv};
}

NodeType make_vector_warp() {
  NodeType t;
  t.name = "vector_warp_grayscale";
  t.category = "filter";
  t.doc =
      "Displaces the input by a vector map: out(x) = in(x + intensity (2 RG - 1)) in UV (green flipped for OpenGL "
      "maps).";
  t.inputs = {def::input("input", SlotAccept::Gray, "Image to warp."),
              def::input("vector_map", SlotAccept::Color, "Vector map: red = u, green = v, 0.5 = no motion.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Warped image.")};
  t.params = {def::real("intensity", 1.0, 0.0, 16.0, "Displacement (UV) of a full-scale vector."),
              def::choice("vector_format", {"directx", "opengl"}, 0, "Convention of the vector map's green channel.")};
  t.kernel = [](NodeContext& c) {
    auto [du, dv] = decode_vectors(c.in(1), c.i("vector_format") == 1);
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor k = c.f4("intensity");
    c.outputs = {ops::sample_wrap(c.in(0), u + du * k, v + dv * k)};
  };
  return t;
}

NodeType make_vector_morph() {
  NodeType t;
  t.name = "vector_morph_grayscale";
  t.category = "filter";
  t.doc =
      "Advects the input along a vector field (8 steps following the field, amount UV in all for a full-scale "
      "vector). Without vector_field the input's own slope (/16) is used. Approximation of Substance's morph.";
  t.inputs = {def::input("input", SlotAccept::Gray, "Image to morph."),
              def::input("vector_field", SlotAccept::Color, "Vector map: red = u, green = v, 0.5 = no motion.", false)};
  t.outputs = {def::output(OutputKindRule::Gray, "Morphed image.")};
  t.params = {def::real("amount", 0.1, 0.0, 4.0, "Total travel (UV) of a full-scale vector.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor field;
    if (c.has(1)) {
      auto [du, dv] = decode_vectors(c.in(1), false);
      field = at::cat({du, dv}, 1);
    } else {
      auto [gu, gv] = ops::gradient_wrap(c.in(0));
      field = at::cat({gu, gv}, 1) / 16.0;
    }
    auto [u, v] = ops::uv_grid(c.res, c.options());
    constexpr int N = 8;
    at::Tensor step = c.f4("amount") / static_cast<double>(N);
    at::Tensor pu = u.expand({c.batch, 1, c.res, c.res}), pv = v.expand({c.batch, 1, c.res, c.res});
    for (int i = 0; i < N; ++i) {
      at::Tensor f = ops::sample_wrap(field, pu, pv);
      pu = pu + f.narrow(1, 0, 1) * step;
      pv = pv + f.narrow(1, 1, 1) * step;
    }
    c.outputs = {ops::sample_wrap(c.in(0), pu, pv)};
  };
  return t;
}

NodeType make_blur_hq_gray() { return make_blur_hq(false); }
NodeType make_blur_hq_color() { return make_blur_hq(true); }
NodeType make_safe_transform_gray() { return make_safe_transform(false); }
NodeType make_safe_transform_color() { return make_safe_transform(true); }
NodeType make_slope_blur_gray() { return make_slope_blur("slope_blur_grayscale", false); }
NodeType make_slope_blur_gray2() { return make_slope_blur("slope_blur_grayscale_2", false); }
NodeType make_slope_blur_color() { return make_slope_blur("slope_blur", true); }

}  // namespace

MATGRAPH_REGISTER_NODES(lib_filters_spatial) {
  registry.add(make_blur_hq_gray());
  registry.add(make_blur_hq_color());
  registry.add(make_safe_transform_gray());
  registry.add(make_safe_transform_color());
  registry.add(make_slope_blur_gray());
  registry.add(make_slope_blur_gray2());
  registry.add(make_slope_blur_color());
  registry.add(make_mosaic());
  registry.add(make_non_uniform_blur());
  registry.add(make_edge_detect());
  registry.add(make_highpass());
  registry.add(make_vector_warp());
  registry.add(make_vector_morph());
}

}  // namespace matgraph
