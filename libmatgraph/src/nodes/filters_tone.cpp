// Tone and colour adjustments: levels, hsl, gradient (gradient map), grayscaleconversion.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

NodeType make_levels() {
  NodeType t;
  t.name = "levels";
  t.category = "adjustment";
  t.doc =
      "Remaps values per channel: [levelinlow, levelinhigh] to [leveloutlow, levelouthigh], with levelinmid "
      "the input that maps to mid grey (a gamma curve). Grayscale images use the first component.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to adjust.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Adjusted image.")};
  t.params = {def::vec("levelinlow", {0, 0, 0, 0}, 0.0, 1.0, "Input black point per channel (RGBA)."),
              def::vec("levelinmid", {0.5, 0.5, 0.5, 0.5}, 0.0, 1.0, "Input value mapped to mid grey, per channel."),
              def::vec("levelinhigh", {1, 1, 1, 1}, 0.0, 1.0, "Input white point per channel."),
              def::vec("leveloutlow", {0, 0, 0, 0}, 0.0, 1.0, "Output value for the input black point."),
              def::vec("levelouthigh", {1, 1, 1, 1}, 0.0, 1.0, "Output value for the input white point.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    const std::int64_t C = x.size(1);
    at::Tensor lo = ops::per_channel(c, "levelinlow", C), hi = ops::per_channel(c, "levelinhigh", C);
    at::Tensor mid = at::clamp(ops::per_channel(c, "levelinmid", C), 1e-3, 1.0 - 1e-3);
    at::Tensor span = hi - lo;
    // Keep the sign of the span (inverted levels are allowed) but never divide by ~0.
    span = at::where(at::abs(span) < 1e-4, at::where(span < 0, at::full_like(span, -1e-4), at::full_like(span, 1e-4)),
                     span);
    at::Tensor tn = at::clamp((x - lo) / span, 0.0, 1.0);
    at::Tensor gamma = std::log(0.5) / at::log(mid);  // mid -> 0.5
    at::Tensor tg = at::pow(tn + 1e-12, gamma);
    c.outputs = {ops::mix(ops::per_channel(c, "leveloutlow", C), ops::per_channel(c, "levelouthigh", C), tg)};
  };
  return t;
}

// RGB <-> HSL on B x 3 x H x W tensors, differentiable almost everywhere.
std::array<at::Tensor, 3> rgb_to_hsl(const at::Tensor& rgb) {
  at::Tensor r = rgb.narrow(1, 0, 1), g = rgb.narrow(1, 1, 1), b = rgb.narrow(1, 2, 1);
  at::Tensor mx = at::maximum(at::maximum(r, g), b), mn = at::minimum(at::minimum(r, g), b);
  at::Tensor l = (mx + mn) * 0.5, d = mx - mn;
  at::Tensor dd = at::clamp(d, 1e-7, 1e9);
  at::Tensor s = at::where(d < 1e-7, at::zeros_like(d), d / at::clamp(1.0 - at::abs(2.0 * l - 1.0), 1e-7, 1e9));
  at::Tensor h =
      at::where(mx == r, at::remainder((g - b) / dd, 6.0), at::where(mx == g, (b - r) / dd + 2.0, (r - g) / dd + 4.0)) /
      6.0;
  h = at::where(d < 1e-7, at::zeros_like(h), h);
  return {h, at::clamp(s, 0.0, 1.0), l};
}

at::Tensor hsl_to_rgb(const at::Tensor& h, const at::Tensor& s, const at::Tensor& l) {
  at::Tensor a = s * at::minimum(l, 1.0 - l);
  auto f = [&](double n) {
    at::Tensor k = at::remainder(n + h * 12.0, 12.0);
    return l - a * at::clamp(at::minimum(k - 3.0, 9.0 - k), -1.0, 1.0);
  };
  return at::cat({f(0), f(8), f(4)}, 1);
}

NodeType make_hsl() {
  NodeType t;
  t.name = "hsl";
  t.category = "adjustment";
  t.doc = "Shifts hue, saturation and lightness; 0.5 leaves each unchanged. Alpha passes through.";
  t.inputs = {def::input("input1", SlotAccept::Color, "Colour image (a grayscale one is promoted).")};
  t.outputs = {def::output(OutputKindRule::Color, "Adjusted colour image.")};
  t.params = {
      def::real("hue", 0.5, 0.0, 1.0,
                "Hue rotation: 2 (hue - 0.5) of a full turn, so 0, 0.5 and 1 leave the hue unchanged."),
      def::real("saturation", 0.5, 0.0, 1.0, "Saturation offset: adds 2 (saturation - 0.5), clamped to [0, 1]."),
      def::real("luminosity", 0.5, 0.0, 1.0, "Lightness offset: adds 2 (luminosity - 0.5), clamped to [0, 1].")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    auto [h, s, l] = rgb_to_hsl(x.narrow(1, 0, 3));
    // Substance's reading (as DiffMat's, which was checked against it): every offset is
    // 2 (value - 0.5), the hue's in turns, so hue 0 and 1 are full turns (Substance Source graphs
    // drive hue as hue_shift x 0.5 with hue_shift defaulting to 0).
    at::Tensor dh = (c.f4("hue") - 0.5) * 2.0, ds = (c.f4("saturation") - 0.5) * 2.0,
               dl = (c.f4("luminosity") - 0.5) * 2.0;
    h = h + dh;
    s = at::clamp(s + ds, 0.0, 1.0);
    l = at::clamp(l + dl, 0.0, 1.0);
    c.outputs = {at::cat({at::clamp(hsl_to_rgb(h, s, l), 0.0, 1.0), x.narrow(1, 3, 1)}, 1)};
  };
  return t;
}

NodeType make_gradient_map() {
  NodeType t;
  t.name = "gradient";
  t.category = "adjustment";
  t.doc = "Gradient map: replaces each grey level by the colour of a gradient defined by keys (position, RGBA).";
  t.inputs = {def::input("input1", SlotAccept::Gray, "Grayscale image whose values index the gradient.")};
  t.outputs = {
      def::output(OutputKindRule::ColorSwitch, "Colour (or, with colorswitch off, the keys' first component).")};
  t.params = {
      def::records("gradientrgba", 5, {0, 0, 0, 0, 1, 1, 1, 1, 1, 1}, {0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}, 0, 64,
                   "Gradient keys: [position, r, g, b, a] each; sorted by position when evaluated; none gives black."),
      def::boolean("colorswitch", true, "true: colour output; false: grayscale output."),
      def::choice("interpmode", {"none", "linear"}, 1,
                  "linear interpolates between keys; none holds each key's colour up to the next key.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);  // B x 1 x H x W
    at::Tensor keys = c.f("gradientrgba");
    const std::int64_t K = keys.size(1) / 5;
    const bool color_out = c.output_kinds[0] == ChannelKind::Color;
    if (K == 0) {  // no keys: black (transparent for colour), as Substance shows an empty gradient
      c.outputs = {at::zeros({c.batch, color_out ? 4 : 1, c.res, c.res}, c.options())};
      return;
    }
    keys = keys.view({c.batch, K, 5});
    at::Tensor order = std::get<1>(at::sort(keys.select(2, 0).detach(), 1));
    keys = keys.gather(1, order.unsqueeze(2).expand({c.batch, K, 5}));
    const bool color = c.output_kinds[0] == ChannelKind::Color;
    const std::int64_t C = color ? 4 : 1;
    auto col = [&](std::int64_t k) { return keys.select(1, k).narrow(1, 1, C).view({c.batch, C, 1, 1}); };
    auto pos = [&](std::int64_t k) { return keys.select(1, k).select(1, 0).view({c.batch, 1, 1, 1}); };
    at::Tensor out = col(0).expand({c.batch, C, c.res, c.res});
    for (std::int64_t k = 0; k + 1 < K; ++k) {
      at::Tensor w;
      if (c.i("interpmode") == 1) {
        w = at::clamp((x - pos(k)) / at::clamp(pos(k + 1) - pos(k), 1e-6, 1.0), 0.0, 1.0);
      } else {
        w = (x >= pos(k + 1)).to(x.scalar_type());
      }
      out = out + (col(k + 1) - col(k)) * w;
    }
    c.outputs = {out};
  };
  return t;
}

NodeType make_grayscale() {
  NodeType t;
  t.name = "grayscaleconversion";
  t.category = "adjustment";
  t.doc = "Converts a colour image to grayscale as a weighted sum of its channels.";
  t.inputs = {def::input("input1", SlotAccept::Color, "Colour image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Grayscale image, clamped to [0,1].")};
  t.params = {
      def::vec("channelsweights", {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0.0}, 0.0, 1.0, "Weights of R, G, B and A.")};
  t.kernel = [](NodeContext& c) { c.outputs = {at::clamp(ops::to_gray(c.in(0), c.f("channelsweights")), 0.0, 1.0)}; };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(filters_tone) {
  registry.add(make_levels());
  registry.add(make_hsl());
  registry.add(make_gradient_map());
  registry.add(make_grayscale());
}

}  // namespace matgraph
