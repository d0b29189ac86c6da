#include <catch2/catch.hpp>

#include "support.hpp"

using namespace matgraph;

namespace {
Maps flat(double base, double rough, double metal, int R = 64) {
  Maps m;
  m.basecolor = at::full({1, 3, R, R}, base);
  m.normal = at::cat({at::full({1, 2, R, R}, 0.5), at::ones({1, 1, R, R})}, 1);
  m.roughness = at::full({1, 1, R, R}, rough);
  m.metallic = at::full({1, 1, R, R}, metal);
  return m;
}
}  // namespace

TEST_CASE("a flat material renders radially symmetric and brightest at the centre", "[render]") {
  at::Tensor img = render(flat(0.5, 0.5, 0.0));
  REQUIRE(img.sizes() == at::IntArrayRef({1, 3, 64, 64}));
  CHECK(at::allclose(img, at::flip(img, {3}), 1e-5, 1e-5));
  CHECK(at::allclose(img, at::flip(img, {2}), 1e-5, 1e-5));
  CHECK(at::allclose(img, img.transpose(2, 3), 1e-5, 1e-5));
  const double centre = img[0][0][31][31].item<double>(), corner = img[0][0][0][0].item<double>();
  CHECK(centre > corner);
  CHECK(img.max().item<double>() == Approx(centre).margin(1e-6));
}

TEST_CASE("rougher surfaces widen and dim the highlight", "[render]") {
  at::Tensor glossy = render(flat(0.2, 0.2, 0.0)), rough = render(flat(0.2, 0.7, 0.0));
  CHECK(glossy[0][0][31][31].item<double>() > rough[0][0][31][31].item<double>());
  // Halfway to the edge the rough surface is brighter.
  CHECK(rough[0][0][31][48].item<double>() > glossy[0][0][31][48].item<double>());
}

TEST_CASE("black metal shows only a specular lobe tinted by the base colour", "[render]") {
  at::Tensor black = render(flat(0.0, 0.4, 1.0));
  CHECK(black[0][0][0][0].item<double>() < 0.02);  // no diffuse term
  Maps gold = flat(0.0, 0.9, 1.0);                 // rough enough that the lobe does not saturate
  gold.basecolor = at::tensor({1.0f, 0.8f, 0.3f}).view({1, 3, 1, 1}).expand({1, 3, 64, 64});
  at::Tensor g = render(gold);
  CHECK(g[0][0][31][31].item<double>() > g[0][2][31][31].item<double>());
}

TEST_CASE("render is differentiable in the maps and batched", "[render]") {
  Maps m = flat(0.5, 0.5, 0.0, 32);
  m.roughness = m.roughness.clone().requires_grad_(true);
  render(m).sum().backward();
  CHECK(m.roughness.grad().abs().sum().item<double>() > 0);
  Maps two = flat(0.5, 0.5, 0.0, 32);
  two.basecolor = at::cat({two.basecolor, at::full({1, 3, 32, 32}, 0.2)}, 0);
  at::Tensor img = render(two);
  CHECK(img.size(0) == 2);
  CHECK(at::allclose(img.narrow(0, 0, 1), render(flat(0.5, 0.5, 0.0, 32)), 1e-6, 1e-6));
}

TEST_CASE("missing maps take defaults, wrong shapes are rejected", "[render]") {
  Maps only;
  only.basecolor = at::full({1, 3, 16, 16}, 0.5);
  CHECK(render(only).size(2) == 16);
  Maps bad = flat(0.5, 0.5, 0.0, 16);
  bad.roughness = at::zeros({1, 1, 8, 8});
  CHECK_THROWS_AS(render(bad), EvalError);
  CHECK_THROWS_AS(render(Maps{}), EvalError);
}

TEST_CASE("Cook-Torrance is close to the co-located model", "[render]") {
  RenderOptions ct;
  ct.model = ShadingModel::CookTorrance;
  at::Tensor a = render(flat(0.5, 0.5, 0.0)), b = render(flat(0.5, 0.5, 0.0), ct);
  CHECK((a - b).abs().mean().item<double>() < 0.05);
}
