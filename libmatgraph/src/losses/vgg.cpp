// VGG-19 from a user-provided torchvision state dict (safetensors), and the seed's Table 1 style loss.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include "losses/internal.hpp"
#include "matgraph/io.hpp"

namespace matgraph {

namespace {

// torchvision vgg19().features: indices of the 16 convolutions; a pool follows indices 3, 8, 17, 26, 35.
constexpr int kConv[16] = {0, 2, 5, 7, 10, 12, 14, 16, 19, 21, 23, 25, 28, 30, 32, 34};
constexpr int kBlockEnd[5] = {1, 3, 7, 11, 15};  // last convolution (position in kConv) of each block

}  // namespace

Vgg19 Vgg19::load(const std::string& path) {
  SafeTensors st;
  try {
    st = read_safetensors(path);
  } catch (const Error& e) {
    throw ModelError(fmt::format("VGG-19 weights: {}", e.what()));
  }
  Vgg19 v;
  std::int64_t in_ch = 3;
  for (int i : kConv) {
    const std::string wk = fmt::format("features.{}.weight", i), bk = fmt::format("features.{}.bias", i);
    auto w = st.tensors.find(wk), b = st.tensors.find(bk);
    if (w == st.tensors.end() || b == st.tensors.end())
      throw ModelError(fmt::format("VGG-19 weights '{}': no tensor '{}' (expected torchvision's vgg19 state dict)",
                                   path, w == st.tensors.end() ? wk : bk));
    const at::Tensor& W = w->second;
    const at::Tensor& B = b->second;
    if (!at::isFloatingType(W.scalar_type()) || W.dim() != 4 || W.size(1) != in_ch || W.size(2) != 3 || W.size(3) != 3)
      throw ModelError(fmt::format("VGG-19 weights '{}': '{}' has shape {}, expected (out, {}, 3, 3)", path, wk,
                                   fmt::join(W.sizes(), "x"), in_ch));
    if (B.dim() != 1 || B.size(0) != W.size(0))
      throw ModelError(fmt::format("VGG-19 weights '{}': '{}' has shape {}, expected ({})", path, bk,
                                   fmt::join(B.sizes(), "x"), W.size(0)));
    v.weights_.push_back(W.to(at::kFloat).contiguous());
    v.biases_.push_back(B.to(at::kFloat).contiguous());
    in_ch = W.size(0);
  }
  return v;
}

std::vector<at::Tensor> Vgg19::features(const at::Tensor& image) const {
  const at::Tensor mean = at::tensor({0.485f, 0.456f, 0.406f}).reshape({1, 3, 1, 1});
  const at::Tensor stdv = at::tensor({0.229f, 0.224f, 0.225f}).reshape({1, 3, 1, 1});
  at::Tensor x = (image - mean) / stdv;
  std::vector<at::Tensor> out;
  int block = 0;
  for (int i = 0; i < 16; ++i) {
    x = at::relu(at::conv2d(x, weights_[i], biases_[i], 1, 1));
    if (i == kBlockEnd[block]) {
      if (x.size(2) < 2 || x.size(3) < 2) break;
      x = at::avg_pool2d(x, {2, 2});
      out.push_back(x);
      ++block;
    }
  }
  return out;
}

namespace losses_detail {

namespace {

class VggLoss final : public Loss {
 public:
  explicit VggLoss(Vgg19 net) : net_(std::make_shared<const Vgg19>(std::move(net))) {}
  std::string name() const override { return "vgg"; }
  std::unique_ptr<LossTarget> against(const at::Tensor& target) const override {
    struct T final : LossTarget {
      std::shared_ptr<const Vgg19> net;
      std::vector<at::Tensor> grams;
      at::Tensor thumb;
      at::Tensor distance(const at::Tensor& image) override {
        at::Tensor x = as_batch(image, "vgg loss");
        auto feats = net->features(x);
        at::Tensor total = at::zeros({x.size(0)}, x.options());
        const std::size_t n = std::min(feats.size(), grams.size());
        for (std::size_t i = 0; i < n; ++i) total = total + per_item_mean((gram_matrix(feats[i]) - grams[i]).abs());
        return total + 0.1 * per_item_mean((thumbnail(x) - thumb).abs());
      }
    };
    auto p = std::make_unique<T>();
    p->net = net_;
    at::NoGradGuard ng;
    at::Tensor t = as_batch(target, "vgg loss target").narrow(0, 0, 1);
    for (const auto& f : net_->features(t)) p->grams.push_back(gram_matrix(f));
    p->thumb = thumbnail(t);
    return p;
  }

 private:
  std::shared_ptr<const Vgg19> net_;
};

}  // namespace

std::unique_ptr<Loss> make_vgg_loss(const LossOptions& o) {
  if (o.vgg_weights.empty())
    throw ModelError(
        "the vgg loss needs VGG-19 weights: torchvision's vgg19 state dict saved as safetensors "
        "(--vgg-weights FILE)");
  return std::make_unique<VggLoss>(Vgg19::load(o.vgg_weights));
}

}  // namespace losses_detail

}  // namespace matgraph
