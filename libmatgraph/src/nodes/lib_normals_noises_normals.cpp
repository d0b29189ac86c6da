// Substance library normal-map and PBR utility nodes: hbao, ambient_occlusion_2, curvature,
// curvature_smooth, normal_to_height, normal_combine, normal_blend, normal_normalise, normal_color,
// basecolor_metallic_roughness_to_diffuse_specular_glossiness, pbr_metal_reflectance.
#include <array>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

const std::vector<std::string> kNormalFormats = {"directx", "opengl"};

// A tangent-space normal map (B x C x H x W, RGB in [0,1]) as unit-range components; y in the
// DirectX convention (the `normal` node's default: green = -dh/dv).
struct Normal {
  at::Tensor x, y, z;
};
Normal decode(const at::Tensor& img, bool opengl) {
  at::Tensor rgb = img.size(1) >= 3 ? img.narrow(1, 0, 3) : img.expand({img.size(0), 3, img.size(2), img.size(3)});
  rgb = rgb * 2.0 - 1.0;
  Normal n{rgb.narrow(1, 0, 1), rgb.narrow(1, 1, 1), rgb.narrow(1, 2, 1)};
  if (opengl) n.y = -n.y;
  return n;
}
Normal normalized(const Normal& n) {
  at::Tensor len = at::sqrt(n.x * n.x + n.y * n.y + n.z * n.z + 1e-12);
  return {n.x / len, n.y / len, n.z / len};
}
at::Tensor encode(const Normal& n, bool opengl) {
  at::Tensor y = opengl ? -n.y : n.y;
  return at::cat({n.x * 0.5 + 0.5, y * 0.5 + 0.5, n.z * 0.5 + 0.5, at::ones_like(n.x)}, 1);
}

// Convexity of the surface a normal map describes: d(nx)/du + d(ny)/dv (DirectX y), in UV units.
at::Tensor divergence(const Normal& n) {
  auto [dxu, dxv] = ops::gradient_wrap(n.x);
  auto [dyu, dyv] = ops::gradient_wrap(n.y);
  (void)dxv;
  (void)dyu;
  return dxu + dyv;
}

// Several Gaussian blurs of one image (the same as ops::gaussian_blur) sharing its spectrum.
struct MultiBlur {
  at::Tensor spec, k2;
  std::int64_t h, w;
  at::ScalarType type;
  explicit MultiBlur(const at::Tensor& img) : h(img.size(2)), w(img.size(3)), type(img.scalar_type()) {
    auto [kx, ky] = ops::fft_freqs(h, w, img.options());
    k2 = kx * kx + ky * ky;
    spec = at::fft_rfft2(img);
  }
  at::Tensor operator()(const at::Tensor& sigma) const {
    at::Tensor s = sigma.dim() == 0 ? sigma.view({1, 1, 1, 1}) : sigma.view({-1, 1, 1, 1});
    at::Tensor out = at::fft_irfft2(spec * at::exp(-2.0 * M_PI * M_PI * s * s * k2), std::vector<std::int64_t>{h, w});
    return out.scalar_type() == type ? out : out.to(type);
  }
};

// ---- Ambient occlusion ------------------------------------------------------------------------

NodeType make_hbao() {
  NodeType t;
  t.name = "hbao";
  t.category = "filter";
  t.doc =
      "Ambient occlusion (HBAO) from a height map: for `samples` distances r up to `radius` (UV), the horizon "
      "elevation "
      "towards the mean height at r (a Gaussian of sigma r/2) is e = 8 x height_depth x (blur - h) / r; AO = 1 - mean "
      "sin(atan(max(e, 0))). "
      "Approximation: isotropic multi-scale blurred height differences instead of marching horizon rays.";
  t.inputs = {def::input("input", SlotAccept::Gray, "Height map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Ambient occlusion in [0,1]: white open, dark occluded.")};
  t.params = {def::real("height_depth", 0.1, 0.0, 1.0,
                        "Depth of the relief: a white pixel is 8 x height_depth tile widths high."),
              def::real("radius", 0.1, 0.0, 1.0, "Farthest distance that occludes, in UV."),
              def::integer("samples", 8, 1, 32, "Number of distances sampled between 0 and radius (quality)."),
              def::boolean("gpu_optim", true, "Substance's GPU optimisation switch; no effect here.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor h = c.in(0);
    const std::int64_t s = std::max<std::int64_t>(1, c.i("samples"));
    at::Tensor radius = c.f4("radius").clamp_min(1e-4), depth = c.f4("height_depth");
    MultiBlur blur(h);
    at::Tensor occ;
    for (std::int64_t k = 1; k <= s; ++k) {
      at::Tensor r = radius * (static_cast<double>(k) / static_cast<double>(s));
      at::Tensor e = at::relu((blur(r * 0.5) - h) * depth * 8.0 / r);
      at::Tensor term = e / at::sqrt(1.0 + e * e);
      occ = occ.defined() ? occ + term : term;
    }
    c.outputs = {1.0 - occ / static_cast<double>(s)};
  };
  return t;
}

NodeType make_ambient_occlusion_2() {
  NodeType t;
  t.name = "ambient_occlusion_2";
  t.category = "filter";
  t.doc =
      "Ambient occlusion from a height map: the height below its surroundings at three scales (Gaussians of sigma "
      "spreading, "
      "spreading/3, spreading/9 in UV), weighted 1 + equalizer (low, mid, high), AO = 1 - 1.5 x sum, then levels (low, "
      "mid, high input "
      "levels; mid is the input mapped to 0.5). Approximation: a multi-scale blurred height difference, not "
      "Substance's exact filter.";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Height map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Ambient occlusion in [0,1].", "ambient_occlusion")};
  t.params = {
      def::real("spreading", 0.15, 0.0, 1.0, "Size of the occlusion, in UV."),
      def::vec("equalizer", {0, 0, 0}, -1.0, 1.0, "Gain offsets of the low, medium and high frequency occlusion."),
      def::vec("levels", {0, 0.5, 1}, 0.0, 1.0, "Input levels of the result: low, mid (maps to 0.5), high.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor h = c.in(0);
    at::Tensor spread = c.f4("spreading").clamp_min(1e-4);
    at::Tensor eq = c.f("equalizer"), lv = c.f("levels");
    auto e = [&](const at::Tensor& v, int i) { return v.select(1, i).view({c.batch, 1, 1, 1}); };
    at::Tensor occ = at::zeros_like(h);
    const double scales[3] = {1.0, 1.0 / 3.0, 1.0 / 9.0};
    MultiBlur blur(h);
    for (int j = 0; j < 3; ++j) occ = occ + (1.0 + e(eq, j)) * at::relu(blur(spread * scales[j]) - h);
    at::Tensor ao = (1.0 - 1.5 * occ).clamp_min(0.0);
    at::Tensor lo = e(lv, 0), mid = e(lv, 1).clamp(0.01, 0.99), hi = e(lv, 2);
    at::Tensor span = hi - lo;
    span = at::where(span.abs() < 1e-4, at::full_like(span, 1e-4), span);
    at::Tensor x = at::clamp((ao - lo) / span, 1e-6, 1.0);
    at::Tensor gamma = std::log(0.5) / at::log(mid);
    c.outputs = {at::pow(x, gamma)};
  };
  return t;
}

// ---- Curvature ----------------------------------------------------------------------------------

NodeType make_curvature() {
  NodeType t;
  t.name = "curvature";
  t.category = "filter";
  t.doc =
      "Curvature of a normal map: 0.5 + intensity x (d nx/du + d ny/dv) / 512, clamped to [0,1] (white convex, black "
      "concave), "
      "the divergence in UV units (per pixel at 256 px, halved). Approximation: Substance's gain per pixel differs.";
  t.inputs = {def::input("Input", SlotAccept::Color, "Tangent-space normal map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Curvature, mid grey flat.", "Output")};
  t.params = {def::choice("normal_format", kNormalFormats, 0,
                          "Convention of the input: DirectX (green down) or OpenGL (green up)."),
              def::real("intensity", 1.0, 0.0, 16.0, "Gain of the curvature.")};
  t.kernel = [](NodeContext& c) {
    Normal n = decode(c.in(0), c.i("normal_format") == 1);
    c.outputs = {at::clamp(0.5 + c.f4("intensity") * divergence(n) / 512.0, 0.0, 1.0)};
  };
  return t;
}

NodeType make_curvature_smooth() {
  NodeType t;
  t.name = "curvature_smooth";
  t.category = "filter";
  t.doc =
      "Smooth curvature of a normal map: the scale-normalised divergence of the normal, 0.5 + mean over sigma = 1, 2, "
      "4, 8, 16 px "
      "(at 256 px) of sigma x div(blur(normal, sigma)), clamped to [0,1]. Approximation: Substance's filter differs.";
  t.inputs = {def::input("input", SlotAccept::Color, "Tangent-space normal map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Curvature, mid grey flat; white convex.", "height")};
  t.params = {def::choice("normal_format", kNormalFormats, 0,
                          "Convention of the input: DirectX (green down) or OpenGL (green up).")};
  t.kernel = [](NodeContext& c) {
    Normal n = decode(c.in(0), c.i("normal_format") == 1);
    at::Tensor sum;
    MultiBlur bx(n.x), by(n.y);
    for (double px : {1.0, 2.0, 4.0, 8.0, 16.0}) {
      const double sigma = px / 256.0;
      at::Tensor s = at::full({1, 1, 1, 1}, sigma, c.options());
      Normal b{bx(s), by(s), n.z};
      at::Tensor term = divergence(b) * sigma;
      sum = sum.defined() ? sum + term : term;
    }
    c.outputs = {at::clamp(0.5 + sum / 5.0, 0.0, 1.0)};
  };
  return t;
}

// ---- Normal maps ---------------------------------------------------------------------------------

NodeType make_normal_to_height() {
  NodeType t;
  t.name = "normal_to_height";
  t.category = "filter";
  t.doc =
      "Height from a normal map: the periodic least-squares integration of the slopes (-nx/nz, -ny/nz) in the Fourier "
      "domain, "
      "split into low (below ~8 cycles per tile), medium and high (above ~32) frequencies weighted 2 x Relief_Balance, "
      "centred and "
      "scaled so the largest deviation is global_opacity / 2 around 0.5. Approximation: per-image normalisation, our "
      "band split.";
  t.inputs = {def::input("Input", SlotAccept::Color, "Tangent-space normal map.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Height in [0,1].", "height")};
  t.params = {
      def::choice("normal_format", kNormalFormats, 0,
                  "Convention of the input: DirectX (green down) or OpenGL (green up)."),
      def::vec("Relief_Balance", {0.5, 0.5, 0.5}, 0.0, 1.0, "Weights of the low, medium and high frequency relief."),
      def::real("global_opacity", 1.0, 0.0, 1.0, "Contrast of the height around mid grey.")};
  t.kernel = [](NodeContext& c) {
    Normal n = decode(c.in(0), c.i("normal_format") == 1);
    at::Tensor nz = n.z.clamp_min(0.1);
    at::Tensor p = -n.x / nz, q = -n.y / nz;  // dh/du, dh/dv (up to a constant)
    const std::int64_t H = p.size(2), W = p.size(3);
    auto [kx, ky] = ops::fft_freqs(H, W, c.options());
    at::Tensor k2 = kx * kx + ky * ky;
    at::Tensor inv = at::where(k2 > 0, 1.0 / (2.0 * M_PI * k2.clamp_min(1e-12)), at::zeros_like(k2));
    // P = i 2 pi kx Hh, Q = i 2 pi ky Hh  =>  Hh = -i (kx P + ky Q) / (2 pi k^2).
    at::Tensor P = at::fft_rfft2(p), Q = at::fft_rfft2(q);
    at::Tensor num = P * kx + Q * ky;
    at::Tensor Hh = num * c10::complex<double>(0.0, -1.0) * inv;
    at::Tensor rb = c.f("Relief_Balance");
    auto e = [&](int i) { return (rb.select(1, i) * 2.0).view({c.batch, 1, 1, 1}); };
    at::Tensor k = at::sqrt(k2);
    at::Tensor low = at::exp(-(k / 8.0) * (k / 8.0)), high = 1.0 - at::exp(-(k / 32.0) * (k / 32.0));
    at::Tensor mid = 1.0 - low - high;
    at::Tensor transfer = e(0) * low + e(1) * mid + e(2) * high;
    at::Tensor h = at::fft_irfft2(Hh * transfer, std::vector<std::int64_t>{H, W});
    if (h.scalar_type() != p.scalar_type()) h = h.to(p.scalar_type());
    h = h - h.mean({2, 3}, true);
    at::Tensor peak = h.abs().amax({2, 3}, true) + 1e-6;
    c.outputs = {at::clamp(0.5 + 0.5 * c.f4("global_opacity") * h / peak, 0.0, 1.0)};
  };
  return t;
}

NodeType make_normal_combine() {
  NodeType t;
  t.name = "normal_combine";
  t.category = "filter";
  t.doc =
      "Combines two normal maps: whiteout (xy added, z multiplied), channel (xy added, z of the first) or detail "
      "oriented "
      "(reoriented normal mapping: the second map's detail rotated onto the first); renormalised. "
      "Approximation: the order of Substance's technique choices is assumed.";
  t.inputs = {def::input("Input", SlotAccept::Color, "Base normal map."),
              def::input("Input_1", SlotAccept::Color, "Detail normal map.")};
  t.outputs = {def::output(OutputKindRule::Color, "Combined normal map.", "normal")};
  t.params = {def::choice("blend_quality", {"whiteout", "channel", "detail_oriented"}, 0, "Combination technique.")};
  t.kernel = [](NodeContext& c) {
    Normal a = decode(c.in(0), false), b = decode(c.in(1), false);
    Normal r;
    switch (c.i("blend_quality")) {
      case 1: r = {a.x + b.x, a.y + b.y, a.z}; break;
      case 2: {
        // RNM (Barre-Brisebois & Hill): t = a + (0,0,1), u = b * (-1,-1,1), r = t dot(t,u) / t.z - u.
        at::Tensor tz = (a.z + 1.0).clamp_min(1e-4);
        at::Tensor ux = -b.x, uy = -b.y, uz = b.z;
        at::Tensor d = (a.x * ux + a.y * uy + tz * uz) / tz;
        r = {a.x * d - ux, a.y * d - uy, tz * d - uz};
        break;
      }
      default: r = {a.x + b.x, a.y + b.y, a.z * b.z}; break;
    }
    c.outputs = {encode(normalized(r), false)};
  };
  return t;
}

NodeType make_normal_blend() {
  NodeType t;
  t.name = "normal_blend";
  t.category = "filter";
  t.doc =
      "Blends a foreground normal map over a background one: the vectors are mixed by Opacity (times the mask when "
      "Use_Mask) "
      "and renormalised.";
  // NormalBG accepts Any (a grayscale image is read as grey RGB, as a colour slot would promote it);
  // slots are matched by name on import, so their order is free.
  t.inputs = {
      def::input("NormalFG", SlotAccept::Color, "Foreground normal map."),
      def::input("Mask", SlotAccept::Gray, "Optional grayscale mask of the foreground (white where absent).", false),
      def::input("NormalBG", SlotAccept::Any, "Background normal map.")};
  t.outputs = {def::output(OutputKindRule::Color, "Blended normal map.")};
  t.params = {def::real("Opacity", 0.5, 0.0, 1.0, "Weight of the foreground."),
              def::boolean("Use_Mask", true, "Multiply the opacity by the mask input.")};
  t.kernel = [](NodeContext& c) {
    Normal f = decode(c.in(0), false), b = decode(c.in(2), false);
    at::Tensor w = c.f4("Opacity");
    if (c.has(1) && c.b("Use_Mask")) w = w * c.in(1);
    Normal r{ops::mix(b.x, f.x, w), ops::mix(b.y, f.y, w), ops::mix(b.z, f.z, w)};
    c.outputs = {encode(normalized(r), false)};
  };
  return t;
}

NodeType make_normal_normalise() {
  NodeType t;
  t.name = "normal_normalise";
  t.category = "filter";
  t.doc = "Rescales every vector of a normal map to unit length (alpha 1).";
  t.inputs = {def::input("Normal", SlotAccept::Color, "Normal map.")};
  t.outputs = {def::output(OutputKindRule::Color, "Normalised normal map.")};
  t.kernel = [](NodeContext& c) { c.outputs = {encode(normalized(decode(c.in(0), false)), false)}; };
  return t;
}

NodeType make_normal_color() {
  NodeType t;
  t.name = "normal_color";
  t.category = "generator";
  t.doc =
      "A uniform normal-map colour: the normal tilted by Slope_Angle (turns, 0.25 = 90 degrees) towards Direction "
      "(turns, 0 = +x, "
      "0.25 = +y), n = (sin s cos d, sin s sin d, cos s); Invert_Y flips green.";
  t.outputs = {def::output(OutputKindRule::Color, "Uniform normal map.")};
  t.params = {def::real("Direction", 0.0, 0.0, 1.0, "Direction of the tilt, in turns."),
              def::real("Slope_Angle", 0.0, 0.0, 0.25, "Tilt from straight up, in turns."),
              def::boolean("Invert_Y", false, "Flip the green channel (the other normal convention).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor d = c.f4("Direction") * (2.0 * M_PI), s = c.f4("Slope_Angle") * (2.0 * M_PI);
    at::Tensor one = at::ones({c.batch, 1, c.res, c.res}, c.options());
    Normal n{at::sin(s) * at::cos(d) * one, at::sin(s) * at::sin(d) * one, at::cos(s) * one};
    c.outputs = {encode(n, c.b("Invert_Y"))};
  };
  return t;
}

// ---- PBR conversions -------------------------------------------------------------------------------

at::Tensor srgb_to_linear(const at::Tensor& x) {
  at::Tensor xc = x.clamp(0.0, 1.0);
  return at::where(xc <= 0.04045, xc / 12.92, at::pow((xc + 0.055) / 1.055, 2.4));
}
at::Tensor linear_to_srgb(const at::Tensor& x) {
  at::Tensor xc = x.clamp(0.0, 1.0);
  return at::where(xc <= 0.0031308, xc * 12.92, 1.055 * at::pow(xc.clamp_min(0.0031308), 1.0 / 2.4) - 0.055);
}

NodeType make_bmr_to_dsg() {
  NodeType t;
  t.name = "basecolor_metallic_roughness_to_diffuse_specular_glossiness";
  t.category = "filter";
  t.doc =
      "Metallic/roughness to specular/glossiness PBR maps: in linear colour, diffuse = basecolor (1 - metallic), "
      "specular = "
      "lerp(0.04, basecolor, metallic); both back to sRGB; glossiness = 1 - roughness.";
  t.inputs = {def::input("basecolor", SlotAccept::Color, "Base colour (sRGB)."),
              def::input("metallic", SlotAccept::Gray, "Metallic map."),
              def::input("roughness", SlotAccept::Gray, "Roughness map.")};
  t.outputs = {def::output(OutputKindRule::Color, "Diffuse colour (sRGB), alpha of the base colour.", "diffuse"),
               def::output(OutputKindRule::Color, "Specular colour (sRGB).", "specular"),
               def::output(OutputKindRule::Gray, "Glossiness.", "glossiness")};
  t.kernel = [](NodeContext& c) {
    at::Tensor bc = c.in(0), m = c.in(1).clamp(0.0, 1.0);
    at::Tensor lin = srgb_to_linear(bc.narrow(1, 0, 3));
    at::Tensor diffuse = linear_to_srgb(lin * (1.0 - m));
    at::Tensor spec = linear_to_srgb(0.04 * (1.0 - m) + lin * m);
    c.outputs = {at::cat({diffuse, bc.narrow(1, 3, 1)}, 1), at::cat({spec, at::ones_like(m)}, 1), 1.0 - c.in(2)};
  };
  return t;
}

NodeType make_metal_reflectance() {
  NodeType t;
  t.name = "pbr_metal_reflectance";
  t.category = "generator";
  t.doc =
      "Uniform sRGB base colour of a common metal (measured reflectance at normal incidence). "
      "Approximation: the order of Substance's metal list is assumed.";
  t.outputs = {def::output(OutputKindRule::Color, "Uniform metal colour.")};
  t.params = {def::choice(
      "metal_colors",
      {"iron", "silver", "aluminium", "gold", "copper", "chromium", "nickel", "titanium", "cobalt", "platinum"}, 0,
      "The metal.")};
  t.kernel = [](NodeContext& c) {
    static const std::array<std::array<double, 3>, 10> rgb = {{{198, 198, 200},
                                                               {252, 250, 245},
                                                               {245, 246, 246},
                                                               {255, 226, 155},
                                                               {250, 208, 192},
                                                               {196, 197, 197},
                                                               {211, 202, 186},
                                                               {194, 186, 177},
                                                               {211, 210, 207},
                                                               {213, 208, 200}}};
    const auto& v = rgb[static_cast<std::size_t>(std::clamp<std::int64_t>(c.i("metal_colors"), 0, 9))];
    at::Tensor col =
        at::tensor(std::vector<double>{v[0] / 255.0, v[1] / 255.0, v[2] / 255.0, 1.0}, c.options()).view({1, 4, 1, 1});
    c.outputs = {col.expand({c.batch, 4, c.res, c.res}).contiguous()};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(lib_normals_noises_normals) {
  registry.add(make_hbao());
  registry.add(make_ambient_occlusion_2());
  registry.add(make_curvature());
  registry.add(make_curvature_smooth());
  registry.add(make_normal_to_height());
  registry.add(make_normal_combine());
  registry.add(make_normal_blend());
  registry.add(make_normal_normalise());
  registry.add(make_normal_color());
  registry.add(make_bmr_to_dsg());
  registry.add(make_metal_reflectance());
}

}  // namespace matgraph
