// Sliced Wasserstein texture loss (Heitz et al. 2021): per feature layer, project features on random
// unit directions, sort, and compare the sorted projections (new directions on every call).
#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>

#include <optional>

#include "losses/internal.hpp"

namespace matgraph::losses_detail {

namespace {

constexpr std::int64_t kMaxSamples = 4096;

// The feature layers compared: the random network's, or the image and VGG-19's when weights are given.
struct Layers {
  explicit Layers(const LossOptions& o) : net(o.seed) {
    if (!o.vgg_weights.empty()) vgg = Vgg19::load(o.vgg_weights);
  }
  std::vector<at::Tensor> operator()(const at::Tensor& x) const {
    if (!vgg) return net.features(x);
    std::vector<at::Tensor> f = vgg->features(x);
    f.insert(f.begin(), x);
    return f;
  }
  RandomNet net;
  std::optional<Vgg19> vgg;
};

class SwdLoss final : public Loss {
 public:
  explicit SwdLoss(const LossOptions& o) : seed_(o.seed), layers_(std::make_shared<const Layers>(o)) {}
  std::string name() const override { return "swd"; }

  std::unique_ptr<LossTarget> against(const at::Tensor& target) const override {
    struct T final : LossTarget {
      std::shared_ptr<const Layers> layers;
      std::vector<at::Tensor> feats;  // 1 x C x N
      at::Generator gen;
      // At most kMaxSamples feature vectors per layer, a new random subset on every call (the sorted
      // projections then estimate the same quantiles at a fraction of the sorting cost).
      at::Tensor subsample(const at::Tensor& f) {
        const std::int64_t N = f.size(2);
        if (N <= kMaxSamples) return f;
        return f.index_select(2, at::randperm(N, gen, at::TensorOptions().dtype(at::kLong)).narrow(0, 0, kMaxSamples));
      }
      at::Tensor distance(const at::Tensor& image) override {
        at::Tensor x = as_batch(image, "swd loss");
        auto f = (*layers)(x);
        at::Tensor total = at::zeros({x.size(0)}, x.options());
        const std::size_t n = std::min(f.size(), feats.size());
        for (std::size_t i = 0; i < n; ++i) {
          const std::int64_t C = feats[i].size(1);
          at::Tensor dirs = at::normal(0.0, 1.0, {C, C}, gen, x.options());
          dirs = dirs / dirs.norm(2, 1, true);
          at::Tensor a = at::matmul(dirs, subsample(f[i].reshape({x.size(0), C, -1})));  // B x C x N
          at::Tensor b = at::matmul(dirs, subsample(feats[i]));                          // 1 x C x Nt
          a = std::get<0>(a.sort(2));
          b = std::get<0>(b.sort(2));
          if (b.size(2) != a.size(2)) b = at::upsample_linear1d(b, {a.size(2)}, true);
          total = total + per_item_mean((a - b).pow(2));
        }
        return total / static_cast<double>(n);
      }
    };
    auto p = std::make_unique<T>();
    p->layers = layers_;
    p->gen = at::make_generator<at::CPUGeneratorImpl>(static_cast<std::uint64_t>(seed_) + 0x5EED);
    at::NoGradGuard ng;
    at::Tensor t = as_batch(target, "swd loss target").narrow(0, 0, 1);
    for (const auto& f : (*layers_)(t)) p->feats.push_back(f.reshape({1, f.size(1), -1}).contiguous());
    return p;
  }

 private:
  std::int64_t seed_;
  std::shared_ptr<const Layers> layers_;
};

}  // namespace

std::unique_ptr<Loss> make_swd_loss(const LossOptions& o) { return std::make_unique<SwdLoss>(o); }

}  // namespace matgraph::losses_detail
