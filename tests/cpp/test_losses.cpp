// Losses: identities, invariances, gradients, VGG weights from safetensors, and bad input.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "support.hpp"

using namespace matgraph;

namespace {

at::Tensor render_of(const std::string& example, int res = 64) {
  return render(evaluate(mgtest::example(example), EvalOptions{res}));
}

// A narrow VGG-19 of torchvision's layout with random weights.
std::string random_vgg(std::map<std::string, at::Tensor>* out = nullptr) {
  const int conv[16] = {0, 2, 5, 7, 10, 12, 14, 16, 19, 21, 23, 25, 28, 30, 32, 34};
  const int width[16] = {4, 4, 8, 8, 8, 8, 8, 8, 12, 12, 12, 12, 12, 12, 12, 12};
  std::map<std::string, at::Tensor> t;
  std::int64_t in = 3;
  at::manual_seed(7);
  for (int i = 0; i < 16; ++i) {
    t[fmt::format("features.{}.weight", conv[i])] = at::randn({width[i], in, 3, 3}) * std::sqrt(2.0 / (9.0 * in));
    t[fmt::format("features.{}.bias", conv[i])] = at::zeros({width[i]});
    in = width[i];
  }
  t["classifier.0.weight"] = at::randn({4, 4});  // other keys of the state dict are ignored
  const std::string path = mgtest::temp_path(".safetensors");
  write_safetensors(path, t);
  if (out) *out = t;
  return path;
}

}  // namespace

TEST_CASE("every loss is near zero for identical images and larger for different ones", "[losses]") {
  const at::Tensor wood = render_of("wood"), tiles = render_of("tiles");
  const std::string vgg = random_vgg();
  for (const std::string& name : {"default", "swd", "l1", "vgg"}) {
    INFO(name);
    LossOptions o;
    if (name == "vgg") o.vgg_weights = vgg;
    auto loss = make_loss(name, o);
    CHECK(loss->name() == name);
    const double same = (*loss)(wood, wood).item<double>();
    const double diff = (*loss)(tiles, wood).item<double>();
    CHECK(diff > 0);
    CHECK(same <= 0.05 * diff);
    if (name != "swd") CHECK(same == Approx(0.0).margin(1e-6));  // swd subsamples pixels: an estimate
  }
  std::remove(vgg.c_str());
}

TEST_CASE("the texture losses ignore where the pattern sits", "[losses]") {
  // Tileable renders shifted by a quarter: the same texture for statistics, not for pixels.
  const at::Tensor wood = render_of("wood"), marble = render_of("marble");
  const at::Tensor shifted = at::roll(wood, {16, 16}, {2, 3});
  for (const std::string& name : {"default", "swd"}) {
    INFO(name);
    auto loss = make_loss(name);
    CHECK((*loss)(shifted, wood).item<double>() < 0.2 * (*loss)(marble, wood).item<double>());
  }
  auto l1 = make_loss("l1");
  CHECK(l1->operator()(shifted, wood).item<double>() > 0.2 * l1->operator()(marble, wood).item<double>());
}

TEST_CASE("losses are per image, differentiable, and accept other sizes", "[losses]") {
  const at::Tensor target = render_of("bricks", 64);
  at::Tensor batch = at::cat({render_of("wood", 64), render_of("marble", 64), target}).detach().requires_grad_(true);
  for (const std::string& name : {"default", "swd"}) {
    INFO(name);
    auto loss = make_loss(name);
    at::Tensor l = (*loss)(batch, target);
    REQUIRE(l.sizes() == at::IntArrayRef({3}));
    CHECK(l[2].item<double>() < l[0].item<double>());
    CHECK(l[2].item<double>() < l[1].item<double>());
    l.sum().backward();
    CHECK(at::isfinite(batch.grad()).all().item<bool>());
    CHECK(batch.grad().abs().sum().item<double>() > 0);
    batch.mutable_grad().zero_();
    // A target of another size (a photo) is fine: statistics, not pixels, are compared.
    CHECK(std::isfinite((*loss)(batch, render_of("bricks", 128)).sum().item<double>()));
  }
}

TEST_CASE("the default loss sees colour, brightness and scale changes", "[losses]") {
  const at::Tensor wood = render_of("wood");
  auto loss = make_loss("default");
  auto lt = loss->against(wood);
  const double darker = lt->distance(wood * 0.7).item<double>();
  const double bluer = lt->distance(wood * at::tensor({0.8f, 0.9f, 1.2f}).view({1, 3, 1, 1})).item<double>();
  const double coarser =
      lt->distance(at::upsample_bilinear2d(wood.narrow(2, 0, 32).narrow(3, 0, 32), {64, 64}, false)).item<double>();
  for (double d : {darker, bluer, coarser}) CHECK(d > 0.02);
  CHECK(lt->distance(wood * 0.9).item<double>() < darker);  // more change, more loss
}

TEST_CASE("VGG-19 loads a torchvision-layout state dict of any width", "[losses]") {
  std::map<std::string, at::Tensor> w;
  const std::string path = random_vgg(&w);
  Vgg19 net = Vgg19::load(path);
  REQUIRE(net.weights().size() == 16);
  auto f = net.features(at::rand({2, 3, 64, 64}));
  REQUIRE(f.size() == 5);
  CHECK(f[0].sizes() == at::IntArrayRef({2, 4, 32, 32}));
  CHECK(f[4].sizes() == at::IntArrayRef({2, 12, 2, 2}));
  // The first convolution is torchvision's features.0 applied to ImageNet-normalised input.
  at::Tensor x = at::rand({1, 3, 16, 16});
  at::Tensor n = (x - at::tensor({0.485f, 0.456f, 0.406f}).view({1, 3, 1, 1})) /
                 at::tensor({0.229f, 0.224f, 0.225f}).view({1, 3, 1, 1});
  at::Tensor c1 = at::relu(at::conv2d(n, w["features.0.weight"], w["features.0.bias"], 1, 1));
  at::Tensor c2 = at::relu(at::conv2d(c1, w["features.2.weight"], w["features.2.bias"], 1, 1));
  CHECK(at::allclose(net.features(x)[0], at::avg_pool2d(c2, {2, 2}), 1e-4, 1e-5));

  // A missing tensor, a wrong shape, no file and a corrupt file are ModelErrors that say what is wrong.
  auto broken = [&](const std::string& key, const at::Tensor* replacement) {
    auto copy = w;
    if (replacement) copy[key] = *replacement;
    else copy.erase(key);
    const std::string p = mgtest::temp_path(".safetensors");
    write_safetensors(p, copy);
    try {
      Vgg19::load(p);
      FAIL("no error for " << key);
    } catch (const ModelError& e) {
      CHECK_THAT(e.what(), Catch::Contains(key));
    }
    std::remove(p.c_str());
  };
  broken("features.21.weight", nullptr);
  const at::Tensor bad = at::zeros({4, 5, 3, 3});
  broken("features.2.weight", &bad);
  CHECK_THROWS_AS(Vgg19::load(mgtest::temp_path(".safetensors")), ModelError);
  const std::string junk = mgtest::temp_path(".safetensors");
  {
    std::FILE* fp = std::fopen(junk.c_str(), "wb");
    std::fputs("not a safetensors file at all", fp);
    std::fclose(fp);
  }
  CHECK_THROWS_AS(Vgg19::load(junk), ModelError);
  CHECK_THROWS_AS(make_loss("vgg"), ModelError);  // no weights given
  std::remove(junk.c_str());
  std::remove(path.c_str());
}

TEST_CASE("the swd loss uses VGG features when weights are given", "[losses]") {
  const std::string path = random_vgg();
  LossOptions o;
  o.vgg_weights = path;
  auto loss = make_loss("swd", o);
  const at::Tensor wood = render_of("wood"), tiles = render_of("tiles");
  CHECK((*loss)(tiles, wood).item<double>() > 5 * (*loss)(wood, wood).item<double>());
  std::remove(path.c_str());
}

TEST_CASE("losses reject unknown names and unusable images", "[losses]") {
  CHECK_THROWS_AS(make_loss("perceptual"), Error);
  auto loss = make_loss("default");
  const at::Tensor ok = at::rand({1, 3, 32, 32});
  CHECK_THROWS_AS((*loss)(at::rand({1, 2, 32, 32}), ok), EvalError);
  CHECK_THROWS_AS((*loss)(at::rand({1, 3, 8, 8}), ok), EvalError);
  CHECK_THROWS_AS((*loss)(at::rand({32, 32}), ok), EvalError);
  CHECK_THROWS_AS((*loss)(ok, at::Tensor()), EvalError);
  // Grayscale and RGBA images are accepted as colour images.
  CHECK(std::isfinite((*loss)(at::rand({1, 1, 32, 32}), at::rand({4, 32, 32})).item<double>()));
}

TEST_CASE("Lab conversion and thumbnails match reference values", "[losses]") {
  at::Tensor px =
      at::tensor({1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f}).view({3, 3}).t().reshape({1, 3, 1, 3});
  at::Tensor lab = srgb_to_lab(px);
  CHECK(lab[0][0][0][0].item<double>() == Approx(100.0).margin(0.05));  // white
  CHECK(lab[0][1][0][0].item<double>() == Approx(0.0).margin(0.05));
  CHECK(lab[0][0][0][1].item<double>() == Approx(0.0).margin(0.05));   // black
  CHECK(lab[0][0][0][2].item<double>() == Approx(53.24).margin(0.1));  // sRGB red: L 53.24, a 80.09, b 67.20
  CHECK(lab[0][1][0][2].item<double>() == Approx(80.09).margin(0.2));
  CHECK(lab[0][2][0][2].item<double>() == Approx(67.20).margin(0.2));
  at::Tensor img = at::rand({2, 3, 64, 48});
  at::Tensor th = thumbnail(img, 16);
  CHECK(th.sizes() == at::IntArrayRef({2, 3, 16, 16}));
  CHECK(th.mean().item<double>() == Approx(img.mean().item<double>()).epsilon(1e-4));
  at::Tensor f = at::rand({1, 5, 8, 8});
  at::Tensor g = gram_matrix(f);
  at::Tensor flat = f.reshape({5, 64});
  CHECK(at::allclose(g[0], at::mm(flat, flat.t()) / 64.0, 1e-5, 1e-6));
}
