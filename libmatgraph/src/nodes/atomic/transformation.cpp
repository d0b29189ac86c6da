// `transformation`: Substance atomic node.
#include <algorithm>
#include <cmath>
#include <vector>

#include "nodes/define.hpp"
#include "nodes/ops.hpp"

namespace matgraph::nodes::transformation {

// The mip level each batch item samples from, as Substance does: from its matrix (auto) or
// manualmiplevel (manual). Levels are discrete: no gradient flows through them.
std::vector<int> mip_levels(NodeContext& c) {
  if (c.i("mipmapmode") == 1) return std::vector<int>(c.batch, static_cast<int>(c.i("manualmiplevel")));
  at::Tensor m = c.f("matrix22").detach().to(at::kDouble).contiguous();
  at::Tensor o = c.f("offset").detach().to(at::kDouble).contiguous();
  std::vector<int> levels;
  for (std::int64_t b = 0; b < c.batch; ++b) {
    const std::int64_t row = m.size(0) == 1 ? 0 : b;
    const double* mp = m[row].data_ptr<double>();
    const double* op = o[o.size(0) == 1 ? 0 : b].data_ptr<double>();
    levels.push_back(ops::auto_mip_level({mp, mp + 4}, {op, op + 2}, c.res));
  }
  return levels;
}

NodeType make_transformation() {
  NodeType t;
  t.name = "transformation";
  t.category = "filter";
  t.doc =
      "Transform 2D: out(p) = in(M (p - 0.5) + 0.5 + offset) for p in UV, with matrix22 = [m0 m1 m2 m3] "
      "stored column by column, M = [m0 m2; m1 m3] (Substance's storage order, as DiffMat reads it), and the "
      "offset added in the input's UV after the matrix. A matrix of 2 I repeats the image twice; a rotation "
      "matrix turns it. Outside the tile the image repeats or takes mattecolor.";
  t.inputs = {def::input("input1", SlotAccept::Any, "Image to transform.")};
  t.outputs = {def::output(OutputKindRule::FollowInputs, "Transformed image.")};
  t.params = {
      def::vec("matrix22", {1, 0, 0, 1}, -256.0, 256.0,
               "Sampling matrix stored column by column: [m0 m1 m2 m3] is [m0 m2; m1 m3], applied to output UV."),
      def::vec("offset", {0, 0}, -16.0, 16.0,
               "Translation in UV, added to the sampling position (the content moves by -M^-1 offset)."),
      def::choice("tiling", {"none", "horizontal", "vertical", "both"}, 3, "Directions in which the image repeats."),
      def::choice("filtering", {"bilinear", "nearest"}, 0, "Sampling filter."),
      def::vec("mattecolor", {0, 0, 0, 0}, 0.0, 1.0,
               "Colour outside the image where it does not repeat (first component for grayscale)."),
      def::choice(
          "mipmapmode", {"auto", "manual"}, 0,
          "auto: sample the mip level the matrix needs (box-filtered halvings, as Substance); manual: manualmiplevel."),
      def::integer("manualmiplevel", 0, 0, 12,
                   "manual mipmapmode: sample mip level N (the input halved N times by 2 x 2 means).")};
  t.kernel = [](NodeContext& c) {
    at::Tensor img = c.in(0);
    auto [u, v] = ops::uv_grid(c.res, c.options());
    at::Tensor m = c.f("matrix22"), off = c.f("offset");
    auto e = [&](const at::Tensor& t, int i) { return t.select(1, i).view({c.batch, 1, 1, 1}); };
    at::Tensor x = u - 0.5, y = v - 0.5;
    at::Tensor su = e(m, 0) * x + e(m, 2) * y + 0.5 + e(off, 0);
    at::Tensor sv = e(m, 1) * x + e(m, 3) * y + 0.5 + e(off, 1);
    at::Tensor out = ops::sample_mipped(img, mip_levels(c), su, sv, c.i("filtering") == 0);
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

}  // namespace matgraph::nodes::transformation

namespace matgraph {

MATGRAPH_REGISTER_NODES(transformation) {
  registry.add(
      def::with_test_params(nodes::transformation::make_transformation(),
                            {{"matrix22", ParamValue::vec({1.3, -0.1, 0.2, 1.2})},  // no sample near the tile border
                             {"mattecolor", ParamValue::vec({0.2, 0.3, 0.4, 1})},
                             {"tiling", ParamValue::choice(0)}}));
}

}  // namespace matgraph
