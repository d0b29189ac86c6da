// Spatial filters: blur, transformation (Transform 2D), warp, normal.
#include <cmath>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph {
namespace {

NodeType make_blur() {
  NodeType t;
  t.name = "blur";
  t.category = "filter";
  t.doc =
      "Gaussian blur with wrap-around; intensity is the blur radius (two standard deviations) in pixels "
      "of a 256 px map, like Substance's other length parameters (the same fraction of the tile at every resolution).";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to blur.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Blurred image.")};
  t.params = {def::real("intensity", 10.0, 0.0, 256.0, "Blur radius: two standard deviations, in pixels at 256 px.")};
  t.kernel = [](NodeContext& c) { c.outputs = {ops::gaussian_blur(c.in(0), c.f4("intensity") / 512.0)}; };
  return t;
}

NodeType make_transformation() {
  NodeType t;
  t.name = "transformation";
  t.category = "filter";
  t.doc =
      "Transform 2D: out(x) = in(matrix22 (x - 0.5 - offset) + 0.5) for x in UV. A matrix of 2 I repeats "
      "the image twice; a rotation matrix turns it. Outside the tile the image repeats or takes mattecolor.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to transform.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Transformed image.")};
  t.params = {
      def::vec("matrix22", {1, 0, 0, 1}, -256.0, 256.0, "Sampling matrix [a b; c d] (row major) applied to output UV."),
      def::vec("offset", {0, 0}, -16.0, 16.0, "Translation of the image in UV."),
      def::choice("tiling", {"none", "horizontal", "vertical", "both"}, 3, "Directions in which the image repeats."),
      def::choice("filtering", {"bilinear", "nearest"}, 0, "Sampling filter."),
      def::vec("mattecolor", {0, 0, 0, 0}, 0.0, 1.0,
               "Colour outside the image where it does not repeat (first component for grayscale)."),
      def::choice(
          "mipmapmode", {"auto", "manual"}, 0,
          "auto: prefilter the input when the matrix shrinks it (no aliasing); manual: prefilter by manualmiplevel."),
      def::integer("manualmiplevel", 0, 0, 12,
                   "manual mipmapmode: blur the input as mip level N would (2^N pixels at 512 px).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor img = c.in(0);
    {
      // Mip-map-like prefilter: a Gaussian whose width matches the footprint of one output pixel
      // in the input (auto), or a fixed mip level (manual).
      at::Tensor sigma;
      if (c.i("mipmapmode") == 1) {
        const double level = static_cast<double>(c.i("manualmiplevel"));
        if (level > 0) sigma = at::full({c.batch, 1, 1, 1}, 0.5 * (std::pow(2.0, level) - 1.0) / 512.0, c.options());
      } else {
        at::Tensor m = c.f("matrix22").detach();
        at::Tensor det = (m.select(1, 0) * m.select(1, 3) - m.select(1, 1) * m.select(1, 2)).abs();
        at::Tensor footprint = at::sqrt(det);  // input pixels per output pixel, along each axis
        if (footprint.max().item<double>() > 1.5)
          sigma = (0.5 * at::clamp(footprint - 1.0, 0.0, 1e9) / static_cast<double>(c.res)).view({c.batch, 1, 1, 1});
      }
      if (sigma.defined()) img = ops::gaussian_blur(img, sigma);
    }
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor m = c.f("matrix22"), off = c.f("offset");
    auto e = [&](const at::Tensor& t, int i) { return t.select(1, i).view({c.batch, 1, 1, 1}); };
    at::Tensor x = u - 0.5 - e(off, 0), y = v - 0.5 - e(off, 1);
    at::Tensor su = e(m, 0) * x + e(m, 1) * y + 0.5;
    at::Tensor sv = e(m, 2) * x + e(m, 3) * y + 0.5;
    at::Tensor out = ops::sample_wrap(img, su, sv, c.i("filtering") == 0);
    const std::int64_t tiling = c.i("tiling");
    if (tiling != 3) {
      at::Tensor inside = at::ones_like(su);
      auto in01 = [](const at::Tensor& s) { return ((s >= 0.0) & (s < 1.0)).to(s.scalar_type()); };
      if (tiling == 0 || tiling == 2) inside = inside * in01(su);
      if (tiling == 0 || tiling == 1) inside = inside * in01(sv);
      at::Tensor matte = ops::per_channel(c, "mattecolor", img.size(1));
      out = ops::mix(matte.expand_as(out), out, inside);
    }
    c.outputs = {out};
  };
  return t;
}

NodeType make_warp() {
  NodeType t;
  t.name = "warp";
  t.category = "filter";
  t.doc =
      "Displaces the input along the gradient of a grayscale map: offset = intensity x grad(inputgradient) / 256 "
      "(gradient in UV units, so the warp is the same at every resolution).";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to warp."),
              def::input("inputgradient", SlotAccept::Gray, "Grayscale map whose slopes drive the displacement.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Warped image.")};
  t.params = {def::real("intensity", 1.0, -64.0, 64.0, "Displacement strength (negative: against the slope).")};
  t.kernel = [](NodeContext& c) {
    auto [du, dv] = ops::gradient_wrap(c.in(1));
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor k = c.f4("intensity") / 256.0;
    c.outputs = {ops::sample_wrap(c.in(0), u + k * du, v + k * dv)};
  };
  return t;
}

NodeType make_normal() {
  NodeType t;
  t.name = "normal";
  t.category = "filter";
  t.doc =
      "Height to tangent-space normal map (Sobel slopes): n = normalize(-s dh/du, -s dh/dv, 1) with "
      "s = intensity / 64, stored as n / 2 + 0.5; DirectX convention unless inversedy.";
  t.inputs = {def::input("input1", SlotAccept::Gray, "Height map.")};
  t.outputs = {def::output(OutputKindRule::Color, "Normal map (RGB; alpha 1 or the height).")};
  t.params = {def::real("intensity", 1.0, 0.0, 256.0,
                        "Slope scale: 1 tilts a height step of 1 over 1/64 of the tile to 45 degrees."),
              def::boolean("inversedy", false, "false: DirectX (green down); true: OpenGL (green up)."),
              def::boolean("input2alpha", false, "Store the height in the alpha channel.")};
  t.kernel = [](NodeContext& c) {
    at::Tensor h = c.in(0);
    auto [du, dv] = ops::gradient_wrap(h, true);
    at::Tensor s = c.f4("intensity") / 64.0;
    // Image rows grow downwards (+v). OpenGL's green points up (-v), DirectX's down (+v).
    at::Tensor nx = -s * du;
    at::Tensor ny = c.b("inversedy") ? s * dv : -s * dv;
    at::Tensor nz = at::ones_like(nx);
    at::Tensor len = at::sqrt(nx * nx + ny * ny + nz * nz);
    at::Tensor a = c.b("input2alpha") ? h : at::ones_like(h);
    c.outputs = {at::cat({nx / len * 0.5 + 0.5, ny / len * 0.5 + 0.5, nz / len * 0.5 + 0.5, a}, 1)};
  };
  return t;
}

}  // namespace

MATGRAPH_REGISTER_NODES(filters_spatial) {
  registry.add(make_blur());
  registry.add(make_transformation());
  registry.add(make_warp());
  registry.add(make_normal());
}

}  // namespace matgraph
