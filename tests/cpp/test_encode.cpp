#include <ATen/ATen.h>
#include <catch2/catch.hpp>

#include "matgraph/encode.hpp"
#include "matgraph/eval.hpp"
#include "matgraph/render.hpp"
#include "support.hpp"

using namespace matgraph;

namespace {

at::Tensor render_of(const std::string& name, int res = 128) {
  EvalOptions o;
  o.resolution = res;
  return render(evaluate(mgtest::example(name), o));
}

double sqdist(const at::Tensor& a, const at::Tensor& b) { return descriptor_distances(a, b).item<double>(); }

}  // namespace

TEST_CASE("the texture descriptor: fixed length, deterministic, shapes checked", "[encode]") {
  auto enc = make_encoder();
  CHECK(enc->name() == "texture");
  at::Tensor img = render_of("bricks");
  at::Tensor d = enc->encode(img);
  CHECK(d.sizes() == at::IntArrayRef{1, enc->dim()});
  CHECK(d.scalar_type() == at::kFloat);
  CHECK(at::isfinite(d).all().item<bool>());
  CHECK(at::equal(d, make_encoder("texture")->encode(img)));  // a second encoder is the same function
  CHECK(at::allclose(enc->encode(img.squeeze(0)), d));        // C x H x W accepted
  // A batch gives each image's own vector; RGBA and other sizes are accepted.
  at::Tensor both = at::cat({img, render_of("wood")}, 0);
  at::Tensor db = enc->encode(both);
  CHECK(at::allclose(db.narrow(0, 0, 1), d, 1e-4, 1e-5));
  CHECK(enc->encode(at::cat({img, at::ones_like(img.narrow(1, 0, 1))}, 1)).size(1) == enc->dim());
  CHECK(enc->encode(at::rand({2, 3, 40, 56})).size(0) == 2);
  CHECK_THROWS_AS(enc->encode(at::rand({1, 2, 64, 64})), EvalError);
  CHECK_THROWS_AS(enc->encode(at::rand({1, 3, 8, 8})), EvalError);
  CHECK_THROWS_AS(make_encoder("clip"), ModelError);
}

TEST_CASE("the texture descriptor ignores translation and is robust to lighting, yet tells materials apart",
          "[encode]") {
  auto enc = make_encoder();
  std::vector<at::Tensor> imgs;
  for (const auto& n : mgtest::example_names()) imgs.push_back(render_of(n));
  double nearest_other = 1e30;
  for (std::size_t i = 0; i < imgs.size(); ++i)
    for (std::size_t j = 0; j < imgs.size(); ++j)
      if (i != j) nearest_other = std::min(nearest_other, sqdist(enc->encode(imgs[i]), enc->encode(imgs[j])));
  for (std::size_t i = 0; i < imgs.size(); ++i) {
    INFO(mgtest::example_names()[i]);
    at::Tensor d = enc->encode(imgs[i]);
    // A circular shift of a tileable image: the same descriptor.
    CHECK(sqdist(enc->encode(at::roll(imgs[i], {37, 71}, {2, 3})), d) < 1e-6 * nearest_other);
    // A dimmer light (x 0.7) or a brighter one (x 1.2, clipped) stays far closer than another material.
    CHECK(sqdist(enc->encode(imgs[i] * 0.7), d) < 0.5 * nearest_other);
    CHECK(sqdist(enc->encode(at::clamp(imgs[i] * 1.2, 0.0, 1.0)), d) < nearest_other);
  }
}

TEST_CASE("retrieval recall counts same-label neighbours", "[encode]") {
  // Two tight clusters far apart: every neighbour has the query's label.
  at::Tensor a = at::randn({10, 4}) * 0.01, b = at::randn({10, 4}) * 0.01 + 5.0;
  std::vector<std::int64_t> labels(20, 0);
  for (int i = 10; i < 20; ++i) labels[i] = 1;
  auto r = retrieval_recall(at::cat({a, b}, 0), labels, {1, 5});
  CHECK(r[0] == 1.0);
  CHECK(r[1] == 1.0);
  // Every row its own label: nothing can be found.
  std::vector<std::int64_t> unique(20);
  for (int i = 0; i < 20; ++i) unique[i] = i;
  CHECK(retrieval_recall(at::cat({a, b}, 0), unique)[1] == 0.0);
  // Pairs: recall@1 exact when each point's twin is nearest.
  at::Tensor p = at::tensor({0.0, 0.1, 10.0, 10.1, 20.0, 20.3}, at::kFloat).view({6, 1});
  CHECK(retrieval_recall(p, {0, 0, 1, 1, 2, 2}, {1})[0] == 1.0);
  CHECK(retrieval_recall(p, {0, 1, 1, 2, 2, 0}, {1})[0] == 0.0);
  CHECK_THROWS_AS(retrieval_recall(p, {0, 1}), EvalError);
  CHECK_THROWS_AS(descriptor_distances(at::zeros({2, 3}), at::zeros({2, 4})), EvalError);
}
