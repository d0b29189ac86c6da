// Substance library adjustment nodes: histogram_range, histogram_scan, histogram_select, invert_grayscale,
// invert, auto_levels, contrast_luminosity(_grayscale), convert_to_srgb, replace_color, rgba_merge, rgb-a_split.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

// Divides by a span whose magnitude is kept above 1e-4 (its sign is kept).
at::Tensor safe_span(const at::Tensor& span) {
  return at::where(at::abs(span) < 1e-4, at::where(span < 0, at::full_like(span, -1e-4), at::full_like(span, 1e-4)),
                   span);
}

// Applies f to the colour channels of a colour image (alpha kept) or to a grayscale image.
template <class F>
at::Tensor on_rgb(const at::Tensor& x, F f) {
  if (x.size(1) == 1) return f(x);
  return at::cat({f(x.narrow(1, 0, 3)), x.narrow(1, 3, 1)}, 1);
}

NodeType make_histogram_range() {
  NodeType t;
  t.name = "histogram_range";
  t.category = "adjustment";
  t.doc =
      "Compresses the value range: [0,1] maps linearly to [position - range/2, position + range/2], clipped to [0,1].";
  t.inputs = {def::input("input", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Remapped image.")};
  t.params = {def::real("range", 0.5, 0.0, 1.0, "Width of the output range."),
              def::real("position", 0.5, 0.0, 1.0, "Centre of the output range.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor r = c.f4("range") * 0.5, p = c.f4("position");
    at::Tensor lo = at::clamp(p - r, 0.0, 1.0), hi = at::clamp(p + r, 0.0, 1.0);
    c.outputs = {ops::mix(lo, hi, at::clamp(c.in(0), 0.0, 1.0))};
  };
  return t;
}

NodeType make_histogram_scan() {
  NodeType t;
  t.name = "histogram_scan";
  t.category = "adjustment";
  t.doc =
      "Thresholds the image around a scanned position: a levels whose input black and white points close in "
      "on the position as Contrast goes to 1. Higher Position keeps more of the image white.";
  t.inputs = {def::input("Input_1", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Scanned image in [0,1].")};
  t.params = {def::real("Position", 0.0, 0.0, 1.0, "Scan position: the share of the histogram that turns white."),
              def::real("Contrast", 0.0, 0.0, 1.0, "0: a soft ramp over the whole range; 1: a hard threshold."),
              def::boolean("Invert_Position", false, "Scan from the other end (Position p acts like 1 - p).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor p = c.f4("Position");
    if (!c.b("Invert_Position")) p = 1.0 - p;
    at::Tensor start = (at::maximum(p, at::full_like(p, 0.5)) - 0.5) * 2.0;
    at::Tensor end = at::minimum(p * 2.0, at::ones_like(p));
    at::Tensor w = at::clamp(c.f4("Contrast") * 0.5, 0.0, 1.0);
    at::Tensor lo = at::clamp(ops::mix(start, end, w), 0.0, 1.0), hi = at::clamp(ops::mix(end, start, w), 0.0, 1.0);
    c.outputs = {at::clamp((c.in(0) - lo) / safe_span(hi - lo), 0.0, 1.0)};
  };
  return t;
}

NodeType make_histogram_select() {
  NodeType t;
  t.name = "histogram_select";
  t.category = "adjustment";
  t.doc =
      "Selects a band of values: white at position, falling to black at position +- range; contrast hardens the "
      "falloff. Approximation: a triangular band sharpened linearly.";
  t.inputs = {def::input("input", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Selection mask in [0,1].")};
  t.params = {def::real("position", 0.5, 0.0, 1.0, "Centre of the selected band."),
              def::real("range", 0.25, 0.0, 1.0, "Half width of the band."),
              def::real("contrast", 0.0, 0.0, 1.0, "Hardness of the band's edges.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor d = at::abs(c.in(0) - c.f4("position")) / at::clamp(c.f4("range"), 1e-4, 1.0);
    at::Tensor band = 1.0 - d;
    at::Tensor k = 1.0 / (1.0 - 0.99 * at::clamp(c.f4("contrast"), 0.0, 1.0));
    c.outputs = {at::clamp(band * k, 0.0, 1.0)};
  };
  return t;
}

NodeType make_invert(bool color) {
  NodeType t;
  t.name = color ? "invert" : "invert_grayscale";
  t.category = "adjustment";
  t.doc = color ? "Inverts the colour channels (1 - x); alpha passes through." : "Inverts the image (1 - x).";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to invert.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Inverted image.")};
  t.params = {def::boolean("invert", true, "false passes the image through unchanged.")};
  t.kernel = [](NodeContext& c) {
    if (!c.b("invert")) {
      c.outputs = {c.in(0)};
      return;
    }
    c.outputs = {on_rgb(c.in(0), [](const at::Tensor& x) { return 1.0 - x; })};
  };
  return t;
}

NodeType make_auto_levels() {
  NodeType t;
  t.name = "auto_levels";
  t.category = "adjustment";
  t.doc = "Stretches the image so that its minimum becomes 0 and its maximum 1 (a flat image becomes 0.5).";
  t.inputs = {def::input("Input", SlotAccept::Gray, "Grayscale image.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Normalized image.")};
  t.params = {def::choice("Quality", {"low", "high"}, 1,
                          "Accepted for compatibility: the minimum and maximum are always exact.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    at::Tensor mn = at::amin(x, {1, 2, 3}, true), mx = at::amax(x, {1, 2, 3}, true);
    at::Tensor span = mx - mn;
    at::Tensor flat = span < 1e-6;
    at::Tensor out = (x - mn) / at::where(flat, at::ones_like(span), span);
    c.outputs = {at::clamp(at::where(flat, at::full_like(out, 0.5), out), 0.0, 1.0)};
  };
  return t;
}

NodeType make_contrast_luminosity(bool color) {
  NodeType t;
  t.name = color ? "contrast_luminosity" : "contrast_luminosity_grayscale";
  t.category = "adjustment";
  t.doc =
      "Contrast around mid grey, then a brightness offset: out = (x - 0.5) s + 0.5 + Luminosity, with slope "
      "s = 1 / (1 - Contrast) for positive and 1 + Contrast for negative Contrast; clamped to [0,1]" +
      std::string(color ? " (alpha passes through)" : "") + ". Approximation of Substance's curve.";
  t.inputs = {def::input("Source", color ? SlotAccept::Color : SlotAccept::Gray, "Image to adjust.")};
  t.outputs = {def::output(color ? OutputKindRule::Color : OutputKindRule::Gray, "Adjusted image.")};
  t.params = {def::real("Contrast", 0.0, -1.0, 1.0, "Contrast: positive steepens, negative flattens towards grey."),
              def::real("Luminosity", 0.0, -1.0, 1.0, "Brightness offset.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor k = c.f4("Contrast");
    at::Tensor s = at::where(k >= 0, 1.0 / at::clamp(1.0 - k, 0.01, 1.0), 1.0 + k);
    at::Tensor l = c.f4("Luminosity");
    c.outputs = {on_rgb(c.in(0), [&](const at::Tensor& x) { return at::clamp((x - 0.5) * s + 0.5 + l, 0.0, 1.0); })};
  };
  return t;
}

NodeType make_convert_to_srgb() {
  NodeType t;
  t.name = "convert_to_srgb";
  t.category = "adjustment";
  t.doc = "Converts linear values to sRGB (the standard transfer curve); alpha passes through.";
  t.inputs = {def::input("input", SlotAccept::Any, "Linear image.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "sRGB-encoded image.")};
  t.kernel = [](NodeContext& c) {
    c.outputs = {on_rgb(c.in(0), [](const at::Tensor& x0) {
      at::Tensor x = at::clamp(x0, 0.0, 1.0);
      return at::where(x <= 0.0031308, x * 12.92, 1.055 * at::pow(at::clamp(x, 0.0031308, 1.0), 1.0 / 2.4) - 0.055);
    })};
  };
  return t;
}

NodeType make_replace_color() {
  NodeType t;
  t.name = "replace_color";
  t.category = "adjustment";
  t.doc =
      "Shifts every colour by TargetColor - SourceColor, so SourceColor becomes TargetColor; alpha passes through. "
      "Approximation: Substance shifts hue, saturation and lightness rather than RGB.";
  t.inputs = {def::input("Input", SlotAccept::Color, "Colour image.")};
  t.outputs = {def::output(OutputKindRule::Color, "Recoloured image, clamped to [0,1].")};
  t.params = {def::vec("SourceColor", {0.5, 0.5, 0.5}, 0.0, 1.0, "Colour to replace (RGB)."),
              def::vec("TargetColor", {0.5, 0.5, 0.5}, 0.0, 1.0, "Colour it becomes (RGB).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor d = (c.f("TargetColor") - c.f("SourceColor")).view({c.batch, 3, 1, 1});
    c.outputs = {on_rgb(c.in(0), [&](const at::Tensor& x) { return at::clamp(x + d, 0.0, 1.0); })};
  };
  return t;
}

NodeType make_rgba_merge() {
  NodeType t;
  t.name = "rgba_merge";
  t.category = "channels";
  t.doc = "Builds a colour image from four grayscale channels.";
  t.inputs = {def::input("R", SlotAccept::Gray, "Red channel (black when unconnected).", false),
              def::input("G", SlotAccept::Gray, "Green channel (black when unconnected).", false),
              def::input("B", SlotAccept::Gray, "Blue channel (black when unconnected).", false),
              def::input("A", SlotAccept::Gray, "Alpha channel (opaque when unconnected).", false)};
  t.outputs = {def::output(OutputKindRule::Color, "Merged colour image.")};
  t.kernel = [](NodeContext& c) {
    std::vector<at::Tensor> ch;
    for (int i = 0; i < 4; ++i)
      ch.push_back(c.has(i) ? c.in(i).expand({c.batch, 1, c.res, c.res})
                            : at::full({c.batch, 1, c.res, c.res}, i == 3 ? 1.0 : 0.0, c.options()));
    c.outputs = {at::cat(ch, 1)};
  };
  return t;
}

NodeType make_rgba_split() {
  NodeType t;
  t.name = "rgb-a_split";
  t.category = "channels";
  t.doc = "Splits a colour image into its RGB part (opaque) and its alpha channel.";
  t.inputs = {def::input("RGBA", SlotAccept::Color, "Colour image.")};
  t.outputs = {def::output(OutputKindRule::Color, "The RGB channels with alpha 1.", "RGB"),
               def::output(OutputKindRule::Gray, "The alpha channel.", "A")};
  t.kernel = [](NodeContext& c) {
    at::Tensor x = c.in(0);
    c.outputs = {at::cat({x.narrow(1, 0, 3), at::ones_like(x.narrow(1, 3, 1))}, 1), x.narrow(1, 3, 1).contiguous()};
  };
  return t;
}

NodeType make_invert_gray() { return make_invert(false); }
NodeType make_invert_color() { return make_invert(true); }
NodeType make_cl_gray() { return make_contrast_luminosity(false); }
NodeType make_cl_color() { return make_contrast_luminosity(true); }

}  // namespace

MATGRAPH_REGISTER_NODES(lib_filters_adjust) {
  registry.add(make_histogram_range());
  registry.add(make_histogram_scan());
  registry.add(make_histogram_select());
  registry.add(make_invert_gray());
  registry.add(make_invert_color());
  registry.add(make_auto_levels());
  registry.add(make_cl_gray());
  registry.add(make_cl_color());
  registry.add(make_convert_to_srgb());
  registry.add(make_replace_color());
  registry.add(make_rgba_merge());
  registry.add(make_rgba_split());
}

}  // namespace matgraph
