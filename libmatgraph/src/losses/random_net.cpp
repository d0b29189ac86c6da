// The fixed random multi-scale network: random zero-mean filters whose ReLU responses' Gram matrices
// are strong texture statistics without trained weights (Ustyuzhaninov et al. 2016).
#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>

#include "losses/internal.hpp"

namespace matgraph::losses_detail {

RandomNet::RandomNet(std::int64_t seed, std::int64_t filters, std::int64_t size, int levels) : levels_(levels) {
  at::Generator gen =
      at::make_generator<at::CPUGeneratorImpl>(static_cast<std::uint64_t>(seed) * 2654435761ULL + 12345);
  at::Tensor w = at::normal(0.0, 1.0, {filters, 3, size, size}, gen, at::TensorOptions().dtype(at::kFloat));
  w = w - w.mean({1, 2, 3}, true);  // respond to structure, not to brightness
  w = w / w.reshape({filters, -1}).norm(2, 1).reshape({filters, 1, 1, 1});
  weight_ = w;
}

std::vector<at::Tensor> RandomNet::features(const at::Tensor& image) const {
  std::vector<at::Tensor> out;
  at::Tensor x = image - 0.5;
  for (int l = 0; l < levels_; ++l) {
    if (l > 0) {
      if (x.size(2) < 2 * weight_.size(2) || x.size(3) < 2 * weight_.size(3)) break;
      x = at::avg_pool2d(x, {2, 2});
    }
    out.push_back(x);
    out.push_back(at::relu(at::conv2d(x, weight_)));
  }
  return out;
}

namespace {

// Default loss: random-network Gram matrices (relative L1 per level), a log-magnitude spectrum
// term and a 16x16 Lab thumbnail term.
class DefaultLoss final : public Loss {
 public:
  explicit DefaultLoss(const LossOptions& o) : net_(std::make_shared<const RandomNet>(o.seed)) {}
  std::string name() const override { return "default"; }

  static constexpr std::int64_t kSpectrum = 128;
  static constexpr double kSpectrumWeight = 0.5, kThumbWeight = 1.0;

  static at::Tensor spectrum(const at::Tensor& img) {
    at::Tensor sq = resample(square_crop(img), kSpectrum);
    at::Tensor gray = (0.299 * sq.select(1, 0) + 0.587 * sq.select(1, 1) + 0.114 * sq.select(1, 2));
    gray = gray - gray.mean({1, 2}, true);
    const at::Tensor hann = at::hann_window(kSpectrum, false, at::TensorOptions().dtype(at::kFloat));
    gray = gray * at::outer(hann, hann);
    at::Tensor mag = at::abs(at::fft_rfft2(gray)) / static_cast<double>(kSpectrum);
    return at::avg_pool2d(at::log1p(10.0 * mag).unsqueeze(1), {2, 2});
  }

  std::unique_ptr<LossTarget> against(const at::Tensor& target) const override {
    struct T final : LossTarget {
      std::shared_ptr<const RandomNet> net;  // shared: the target outlives nothing it needs
      std::vector<at::Tensor> grams;
      std::vector<double> scales;
      at::Tensor spec, lab;
      at::Tensor distance(const at::Tensor& image) override {
        at::Tensor x = as_batch(image, "default loss");
        auto feats = net->features(x);
        at::Tensor total = at::zeros({x.size(0)}, x.options());
        const std::size_t n = std::min(feats.size(), grams.size());
        for (std::size_t i = 0; i < n; ++i)
          total = total + per_item_mean((gram_matrix(feats[i]) - grams[i]).abs()) / scales[i];
        total = total / static_cast<double>(n);
        total = total + kSpectrumWeight * per_item_mean((spectrum(x) - spec).abs());
        total = total + kThumbWeight * per_item_mean((srgb_to_lab(thumbnail(square_crop(x))) - lab).abs()) / 100.0;
        return total;
      }
    };
    auto p = std::make_unique<T>();
    p->net = net_;
    at::NoGradGuard ng;
    at::Tensor t = as_batch(target, "default loss target").narrow(0, 0, 1);
    for (const auto& f : net_->features(t)) {
      at::Tensor g = gram_matrix(f);
      p->grams.push_back(g);
      p->scales.push_back(g.abs().mean().item<double>() + 1e-6);
    }
    p->spec = spectrum(t);
    p->lab = srgb_to_lab(thumbnail(square_crop(t)));
    return p;
  }

 private:
  std::shared_ptr<const RandomNet> net_;
};

}  // namespace

std::unique_ptr<Loss> make_default_loss(const LossOptions& o) { return std::make_unique<DefaultLoss>(o); }

}  // namespace matgraph::losses_detail
