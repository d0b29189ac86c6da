// Transformer building blocks on ATen.
#include "models/layers.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

namespace matgraph::models_detail {

namespace {
constexpr double kNegative = -1e9;
}

Store::Store(std::string prefix, std::uint64_t seed)
    : prefix_(std::move(prefix)), gen_(at::detail::createCPUGenerator(seed)) {}

at::Tensor Store::make(const std::string& name, std::vector<std::int64_t> shape, double std) {
  at::Tensor t;
  if (std > 0) {
    t = at::empty(shape, at::kFloat);
    t.normal_(0.0, std, gen_);
  } else if (std == 0) {
    t = at::zeros(shape, at::kFloat);
  } else {
    t = at::ones(shape, at::kFloat);
  }
  t.set_requires_grad(true);
  tensors_[prefix_ + name] = t;
  return t;
}

Linear::Linear(Store& s, const std::string& name, std::int64_t in, std::int64_t out, double std)
    : w(s.make(name + ".weight", {out, in}, std)), b(s.make(name + ".bias", {out}, 0.0)) {}

LayerNorm::LayerNorm(Store& s, const std::string& name, std::int64_t d)
    : g(s.make(name + ".weight", {d}, -1.0)), b(s.make(name + ".bias", {d}, 0.0)) {}

at::Tensor LayerNorm::operator()(const at::Tensor& x) const { return at::layer_norm(x, {g.size(0)}, g, b, 1e-5); }

Embedding::Embedding(Store& s, const std::string& name, std::int64_t n, std::int64_t d)
    : w(s.make(name + ".weight", {n, d}, 0.02)), rows(n) {}

at::Tensor Embedding::operator()(const at::Tensor& idx) const { return at::embedding(w, idx.clamp(0, rows - 1)); }

Block::Block(Store& s, const std::string& name, std::int64_t w, int h, int depth_scale)
    : ln1(s, name + ".ln1", w),
      ln2(s, name + ".ln2", w),
      qkv(s, name + ".attn.qkv", w, 3 * w),
      proj(s, name + ".attn.proj", w, w, 0.02 / std::sqrt(2.0 * depth_scale)),
      fc(s, name + ".mlp.fc", w, 4 * w),
      out(s, name + ".mlp.proj", 4 * w, w, 0.02 / std::sqrt(2.0 * depth_scale)),
      heads(h) {}

at::Tensor Block::forward(const at::Tensor& x, const at::Tensor& c, const at::Tensor& mask) const {
  const auto B = x.size(0), T = x.size(1), W = x.size(2), hw = W / heads;
  at::Tensor h = ln1(x) + c;
  at::Tensor qkv_ = qkv(h).view({B, T, 3, heads, hw}).permute({2, 0, 3, 1, 4});  // 3, B, H, T, hw
  at::Tensor q = qkv_[0], k = qkv_[1], v = qkv_[2];
  at::Tensor att = at::matmul(q, k.transpose(-2, -1)) * (1.0 / std::sqrt(static_cast<double>(hw)));  // B, H, T, T
  if (mask.defined()) att = att + mask;
  att = at::softmax(att, -1);
  at::Tensor a = at::matmul(att, v).transpose(1, 2).reshape({B, T, W});
  at::Tensor y = x + proj(a);
  h = ln2(y) + c;
  return y + out(at::gelu(fc(h), "tanh"));
}

at::Tensor Block::step(const at::Tensor& x, const at::Tensor& c, at::Tensor& kc, at::Tensor& vc, std::int64_t t) const {
  const auto B = x.size(0), W = x.size(2), hw = W / heads;
  at::Tensor h = ln1(x) + c;
  at::Tensor qkv_ = qkv(h).view({B, 1, 3, heads, hw}).permute({2, 0, 3, 1, 4});  // 3, B, H, 1, hw
  kc.narrow(2, t, 1).copy_(qkv_[1]);
  vc.narrow(2, t, 1).copy_(qkv_[2]);
  at::Tensor k = kc.narrow(2, 0, t + 1), v = vc.narrow(2, 0, t + 1);
  at::Tensor att =
      at::softmax(at::matmul(qkv_[0], k.transpose(-2, -1)) * (1.0 / std::sqrt(static_cast<double>(hw))), -1);
  at::Tensor a = at::matmul(att, v).transpose(1, 2).reshape({B, 1, W});
  at::Tensor y = x + proj(a);
  h = ln2(y) + c;
  return y + out(at::gelu(fc(h), "tanh"));
}

Stack::Stack(Store& s, const std::string& name, std::int64_t w, int layers, int heads, int first)
    : lnf(s, name + ".ln_f", w), first_condition(first) {
  for (int l = 0; l < layers; ++l) blocks.emplace_back(s, name + ".layer" + std::to_string(l), w, heads, layers);
}

at::Tensor Stack::forward(const at::Tensor& x, const at::Tensor& cond, const at::Tensor& mask) const {
  at::Tensor h = x;
  for (std::size_t l = 0; l < blocks.size(); ++l)
    h = blocks[l].forward(h, cond.select(1, first_condition + static_cast<std::int64_t>(l)).unsqueeze(1), mask);
  return lnf(h);
}

at::Tensor Stack::step(const at::Tensor& x, const at::Tensor& cond, std::vector<at::Tensor>& kc,
                       std::vector<at::Tensor>& vc, std::int64_t t) const {
  at::Tensor h = x;
  for (std::size_t l = 0; l < blocks.size(); ++l)
    h = blocks[l].step(h, cond.select(1, first_condition + static_cast<std::int64_t>(l)).unsqueeze(1), kc[l], vc[l], t);
  return lnf(h);
}

Condition::Condition(Store& s, std::int64_t dim, std::int64_t w, std::int64_t n)
    : l1(s, "cond.fc1", dim, 2 * w),
      l2(s, "cond.fc2", 2 * w, n * w),
      null_vec(s.make("cond.null", {n, w}, 0.02)),
      layers(n),
      width(w) {}

at::Tensor Condition::operator()(const at::Tensor& cond, const at::Tensor& use_null, std::int64_t batch) const {
  at::Tensor nul = null_vec.unsqueeze(0).expand({batch, layers, width});
  if (!cond.defined()) return nul;
  at::Tensor c = l2(at::gelu(l1(cond), "tanh")).view({batch, layers, width});
  if (!use_null.defined()) return c;
  return at::where(use_null.view({batch, 1, 1}), nul, c);
}

at::Tensor causal_mask(std::int64_t t) { return at::triu(at::full({t, t}, kNegative, at::kFloat), 1); }

at::Tensor key_mask(const at::Tensor& valid) {
  return at::where(valid, at::zeros({}, at::kFloat), at::full({}, kNegative, at::kFloat))
      .unsqueeze(1)
      .unsqueeze(1)
      .to(at::kFloat);
}

}  // namespace matgraph::models_detail
