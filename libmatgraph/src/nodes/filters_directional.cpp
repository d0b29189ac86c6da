// Directional filters (Substance atomic nodes): directionalwarp, dirmotionblur, sharpen, emboss.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

// Splits an image into its colour channels (RGB, or the one grey channel) and its alpha (undefined
// for grayscale); join_alpha puts them back together at the larger of the two batch sizes.
std::pair<at::Tensor, at::Tensor> split_alpha(const at::Tensor& x) {
  if (x.size(1) == 4) return {x.narrow(1, 0, 3), x.narrow(1, 3, 1)};
  return {x, at::Tensor()};
}

at::Tensor join_alpha(const at::Tensor& rgb, const at::Tensor& alpha) {
  if (!alpha.defined()) return rgb;
  const std::int64_t B = std::max(rgb.size(0), alpha.size(0));
  return at::cat(
      {rgb.expand({B, rgb.size(1), rgb.size(2), rgb.size(3)}), alpha.expand({B, 1, alpha.size(2), alpha.size(3)})}, 1);
}

NodeType make_directionalwarp() {
  NodeType t;
  t.name = "directionalwarp";
  t.category = "filter";
  t.doc =
      "Directional Warp: displaces the input along one fixed direction, by an amount that follows a grayscale "
      "map: out(x) = in(x + intensity x inputintensity(x) / 256 x (cos a, sin a)), a = warpangle turns "
      "(x in UV, +v down), so a uniform white intensity input shifts the image by intensity pixels of a 256 px map.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to warp."),
              def::input("inputintensity", SlotAccept::Gray, "Grayscale map scaling the displacement per pixel.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Warped image.")};
  t.params = {def::real("intensity", 10.0, -1024.0, 1024.0,
                        "Displacement for a white intensity input, in pixels at 256 px (Substance slider 0 to 64)."),
              def::real("warpangle", 0.0, -8.0, 8.0,
                        "Direction in turns: 0 samples towards +u (the image moves left), 0.25 towards +v.")};
  t.kernel = [](NodeContext& c) {
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor a = c.f4("warpangle") * (2.0 * M_PI);
    at::Tensor k = c.f4("intensity") / 256.0 * c.in(1);
    c.outputs = {ops::sample_wrap(c.in(0), u + k * at::cos(a), v + k * at::sin(a))};
  };
  return t;
}

NodeType make_dirmotionblur() {
  NodeType t;
  t.name = "dirmotionblur";
  t.category = "filter";
  t.doc =
      "Directional Blur: averages the input over a centred segment of length 2 x intensity pixels at 256 px "
      "along the direction mblurangle (turns); an exact periodic box filter computed in the Fourier domain, "
      "the same at every resolution.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to blur.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Blurred image.")};
  t.params = {def::real("intensity", 10.0, 0.0, 256.0, "Half length of the blur segment, in pixels at 256 px."),
              def::real("mblurangle", 0.0, -8.0, 8.0, "Direction of the blur in turns: 0 horizontal, 0.25 vertical.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor length = c.f4("intensity") * (2.0 / 256.0);
    c.outputs = {ops::line_blur(c.in(0), length, c.f4("mblurangle") * (2.0 * M_PI))};
  };
  return t;
}

NodeType make_sharpen() {
  NodeType t;
  t.name = "sharpen";
  t.category = "filter";
  t.doc =
      "Sharpen (unsharp mask): out = in + 2 intensity (in - blur(in)), the blur a Gaussian of 1 pixel at 256 px "
      "(so intensity matches Substance's 3x3 Laplacian kernel on a 256 px map, at every resolution); wraps; "
      "clamped to [0,1]; alpha passes through.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to sharpen.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Sharpened image.")};
  t.params = {def::real("intensity", 1.0, 0.0, 64.0, "Strength of the sharpening (0 leaves the image unchanged).")};
  t.kernel = [](NodeContext& c) {
    auto [rgb, alpha] = split_alpha(c.in(0));
    at::Tensor sigma = at::full({1, 1, 1, 1}, 1.0 / 256.0, c.options());
    at::Tensor detail = rgb - ops::gaussian_blur(rgb, sigma);
    c.outputs = {join_alpha(at::clamp(rgb + 2.0 * c.f4("intensity") * detail, 0.0, 1.0), alpha)};
  };
  return t;
}

NodeType make_emboss() {
  NodeType t;
  t.name = "emboss";
  t.category = "filter";
  t.doc =
      "Emboss: lights the input by the slopes of a height map. For each axis, s = intensity / 256 x l x dh "
      "(l the light direction (cos, sin) of lightangle turns, dh the height's slope in UV); a positive s adds "
      "s x highlightcolor, a negative one subtracts |s| x (1 - shadowcolor). Clamped to [0,1]; alpha passes through.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to light (a uniform grey gives a classic emboss)."),
              def::input("inputgradient", SlotAccept::Gray, "Height map whose slopes catch the light.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Embossed image.")};
  t.params = {def::real("intensity", 5.0, 0.0, 256.0, "Slope multiplier: the light's strength."),
              def::real("lightangle", 0.0, -8.0, 8.0, "Direction of the light in turns (0 along +u, 0.25 along +v)."),
              def::vec("highlightcolor", {1, 1, 1, 1}, 0.0, 1.0,
                       "Colour added on slopes facing the light (RGBA; grayscale uses the first)."),
              def::vec("shadowcolor", {0, 0, 0, 0}, 0.0, 1.0,
                       "Colour of slopes facing away: black darkens fully, white not at all.")};
  t.kernel = [](NodeContext& c) {
    auto [rgb, alpha] = split_alpha(c.in(0));
    const std::int64_t C = rgb.size(1);
    auto [du, dv] = ops::gradient_wrap(c.in(1));
    at::Tensor a = c.f4("lightangle") * (2.0 * M_PI);
    at::Tensor k = c.f4("intensity") / 256.0;
    at::Tensor hl = ops::per_channel(c, "highlightcolor", C), sh = ops::per_channel(c, "shadowcolor", C);
    at::Tensor offset;
    for (const at::Tensor& s : {k * at::cos(a) * du, k * at::sin(a) * dv}) {
      at::Tensor term = at::relu(s) * hl - at::relu(-s) * (1.0 - sh);
      offset = offset.defined() ? offset + term : term;
    }
    c.outputs = {join_alpha(at::clamp(rgb + offset, 0.0, 1.0), alpha)};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(filters_directional) {
  registry.add(make_directionalwarp());
  registry.add(make_dirmotionblur());
  registry.add(make_sharpen());
  registry.add(make_emboss());
}

}  // namespace matgraph
