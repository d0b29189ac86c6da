// `non_uniform_blur_grayscale`: Substance library, filters / blurs.
#include <algorithm>
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::non_uniform_blur_grayscale {

NodeType make_non_uniform_blur() {
  NodeType t;
  t.name = "non_uniform_blur_grayscale";
  t.category = "filter";
  t.doc =
      "Blur whose reach follows Effect (black: sharp, white: Intensity pixels at 256 px), as Substance's graph "
      "computes it: each pass averages the image with Blades copies of it displaced by Effect x Intensity / 256 "
      "(UV) towards points of an ellipse (Anisotropy flattens it across Angle, Asymmetry pulls its back half "
      "in), turned a little from pass to pass; min(Samples, ceil(pi Intensity)) passes run one after the other "
      "with the reach shrinking as exp(-2 j sqrt(ln 1000 / e) / passes) for pass j.";
  t.inputs = {def::input("Source", SlotAccept::Gray, "Image to blur."),
              def::input("Effect", SlotAccept::Gray, "Grayscale map of the blur amount.")};
  t.outputs = {def::output(OutputKindRule::Gray, "Blurred image.")};
  t.params = {
      def::real("Intensity", 10.0, 0.0, 64.0, "Reach of the blur where Effect is white, pixels at 256 px."),
      def::real("Anisotropy", 0.0, 0.0, 1.0, "0: a round kernel; 1: a line along Angle."),
      def::real("Asymmetry", 0.0, 0.0, 1.0, "Pulls in the kernel's back half: 1 blurs only forwards along Angle."),
      def::real("Angle", 0.0, 0.0, 1.0, "Direction of anisotropy and asymmetry, in turns."),
      def::integer("Samples", 4, 1, 16, "Most passes (each a smaller ring of samples)."),
      def::integer("Blades", 5, 1, 9, "Samples per pass (the corners of the bokeh polygon).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor img = c.in(0), eff = c.in(1);
    auto [u, v] = ops::uv_grid(c.res, c.options());
    const std::int64_t samples = std::clamp<std::int64_t>(c.i("Samples"), 1, 16);
    const std::int64_t blades = std::clamp<std::int64_t>(c.i("Blades"), 1, 9);
    at::Tensor intensity = c.f4("Intensity");
    // Passes per batch item: min(Samples, ceil(pi Intensity)), at least the first.
    at::Tensor passes = at::clamp(at::ceil(intensity.detach() * M_PI), 1.0, static_cast<double>(samples));
    const auto most = static_cast<std::int64_t>(passes.max().item<double>());
    at::Tensor a = c.f4("Angle") * (-2.0 * M_PI);
    at::Tensor sa = at::sin(a), ca = at::cos(a);
    at::Tensor flat = 1.0 - c.f4("Anisotropy"), back = at::clamp(c.f4("Asymmetry") * 0.5, 0.0, 1e9);
    const double shrink = std::sqrt(std::log(1e3) / std::exp(1.0));
    for (std::int64_t j = 0; j < most; ++j) {
      at::Tensor reach = intensity * at::exp(-2.0 * static_cast<double>(j) * shrink / passes) / 256.0 * eff;
      const double turn = 1.0 / static_cast<double>(samples * (j + 1));
      at::Tensor out = img;
      for (std::int64_t i = 1; i <= blades; ++i) {
        const double th = (static_cast<double>(i) / static_cast<double>(blades) + turn) * 2.0 * M_PI;
        at::Tensor f1 = flat * std::sin(th), f2 = back * (std::abs(std::cos(th)) - std::cos(th)) + std::cos(th);
        at::Tensor du = reach * (sa * f1 + ca * f2), dv = reach * (ca * f1 - sa * f2);
        out = ops::mix(out, ops::sample_wrap(img, u + du, v + dv), at::full({}, 1.0 / static_cast<double>(i + 1)));
      }
      img = j == 0 ? out : at::where(passes > static_cast<double>(j), out, img);
    }
    c.outputs = {img};
  };
  return t;
}

}  // namespace matgraph::nodes::non_uniform_blur_grayscale

namespace matgraph {

MATGRAPH_REGISTER_NODES(non_uniform_blur_grayscale) {
  registry.add(def::with_test_params(nodes::non_uniform_blur_grayscale::make_non_uniform_blur(),
                                     {{"Angle", ParamValue::real(0.1)},
                                      {"Anisotropy", ParamValue::real(0.5)},
                                      {"Asymmetry", ParamValue::real(0.5)},
                                      {"Intensity", ParamValue::real(0.3)}}));
}

}  // namespace matgraph
