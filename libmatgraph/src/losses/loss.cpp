// The Loss interface, the factory and the shared image helpers (Gram matrices, Lab, thumbnails).
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <algorithm>

#include "losses/internal.hpp"

namespace matgraph {

LossTarget::~LossTarget() = default;
Loss::~Loss() = default;

at::Tensor Loss::operator()(const at::Tensor& image, const at::Tensor& target) const {
  return against(target)->distance(image);
}

namespace losses_detail {

at::Tensor as_batch(const at::Tensor& image, const char* what) {
  if (!image.defined()) throw EvalError(fmt::format("{}: undefined image", what));
  at::Tensor x = image;
  if (x.dim() == 3) x = x.unsqueeze(0);
  if (x.dim() != 4)
    throw EvalError(fmt::format("{}: expected B x C x H x W or C x H x W, got {} dimensions", what, image.dim()));
  if (x.size(1) == 1) x = x.expand({x.size(0), 3, x.size(2), x.size(3)});
  else if (x.size(1) == 4) x = x.narrow(1, 0, 3);
  else if (x.size(1) != 3) throw EvalError(fmt::format("{}: expected 1, 3 or 4 channels, got {}", what, x.size(1)));
  if (x.size(2) < 16 || x.size(3) < 16)
    throw EvalError(fmt::format("{}: images must be at least 16 x 16 pixels, got {} x {}", what, x.size(3), x.size(2)));
  if (x.size(0) < 1) throw EvalError(fmt::format("{}: empty batch", what));
  return x.scalar_type() == at::kFloat ? x : x.to(at::kFloat);
}

at::Tensor square_crop(const at::Tensor& image) {
  const std::int64_t H = image.size(2), W = image.size(3), s = std::min(H, W);
  return image.narrow(2, (H - s) / 2, s).narrow(3, (W - s) / 2, s);
}

at::Tensor resample(const at::Tensor& image, std::int64_t size) {
  if (image.size(2) == size && image.size(3) == size) return image;
  if (image.size(2) >= size && image.size(3) >= size) return at::adaptive_avg_pool2d(image, {size, size});
  return at::upsample_bilinear2d(image, {size, size}, false);
}

at::Tensor per_item_mean(const at::Tensor& t) { return t.reshape({t.size(0), -1}).mean(1); }

}  // namespace losses_detail

at::Tensor gram_matrix(const at::Tensor& f) {
  if (f.dim() != 4) throw EvalError("gram_matrix: expected B x C x H x W features");
  const at::Tensor flat = f.reshape({f.size(0), f.size(1), -1});
  return at::bmm(flat, flat.transpose(1, 2)) / static_cast<double>(flat.size(2));
}

at::Tensor srgb_to_lab(const at::Tensor& srgb) {
  const at::Tensor c = srgb.clamp(0.0, 1.0);
  const at::Tensor lin = at::where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055).clamp_min(1e-8).pow(2.4));
  const at::Tensor r = lin.select(1, 0), g = lin.select(1, 1), b = lin.select(1, 2);
  // XYZ (D65) relative to the white point.
  const at::Tensor X = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
  const at::Tensor Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const at::Tensor Z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
  constexpr double e = 216.0 / 24389.0, k = 24389.0 / 27.0;
  auto f = [&](const at::Tensor& t) { return at::where(t > e, t.clamp_min(e).pow(1.0 / 3.0), (k * t + 16.0) / 116.0); };
  const at::Tensor fx = f(X), fy = f(Y), fz = f(Z);
  return at::stack({116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)}, 1);
}

at::Tensor thumbnail(const at::Tensor& image, std::int64_t size) {
  if (image.dim() != 4) throw EvalError("thumbnail: expected B x C x H x W");
  return at::adaptive_avg_pool2d(image, {size, size});
}

namespace {

// Mean absolute pixel difference; the target is resampled to the image's size when they differ.
class L1Loss final : public Loss {
 public:
  std::string name() const override { return "l1"; }
  std::unique_ptr<LossTarget> against(const at::Tensor& target) const override {
    struct T final : LossTarget {
      at::Tensor t;
      at::Tensor distance(const at::Tensor& image) override {
        at::Tensor x = losses_detail::as_batch(image, "l1 loss");
        at::Tensor y = t;
        if (y.size(2) != x.size(2) || y.size(3) != x.size(3))
          y = at::upsample_bilinear2d(y, {x.size(2), x.size(3)}, false);
        return losses_detail::per_item_mean((x - y).abs());
      }
    };
    auto p = std::make_unique<T>();
    p->t = losses_detail::as_batch(target, "l1 loss target").detach();
    return p;
  }
};

}  // namespace

const std::vector<std::string>& loss_names() {
  static const std::vector<std::string> names = {"default", "vgg", "swd", "l1"};
  return names;
}

std::unique_ptr<Loss> make_loss(const std::string& name, const LossOptions& o) {
  if (name == "default") return losses_detail::make_default_loss(o);
  if (name == "vgg") return losses_detail::make_vgg_loss(o);
  if (name == "swd") return losses_detail::make_swd_loss(o);
  if (name == "l1") return std::make_unique<L1Loss>();
  throw Error(fmt::format("unknown loss '{}' (expected default, vgg, swd or l1)", name));
}

}  // namespace matgraph
