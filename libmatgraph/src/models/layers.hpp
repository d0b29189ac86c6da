#pragma once
// Internal to the models area: the building blocks (linear, layer norm, embedding, a GPT-2 block
// with the condition added after each layer norm, the condition MLP) written on ATen, and the
// named-tensor store they register into.
#include <ATen/ATen.h>

#include <map>
#include <string>
#include <vector>

namespace matgraph::models_detail {

/// Named learnable tensors of one model part, with the seeded generator that initialises them.
class Store {
 public:
  Store(std::string prefix, std::uint64_t seed);
  /// A new tensor N(0, std) (std 0: zeros; std < 0: ones) under prefix + name.
  at::Tensor make(const std::string& name, std::vector<std::int64_t> shape, double std);
  std::map<std::string, at::Tensor>& tensors() { return tensors_; }
  const std::map<std::string, at::Tensor>& tensors() const { return tensors_; }
  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
  at::Generator gen_;
  std::map<std::string, at::Tensor> tensors_;
};

struct Linear {
  at::Tensor w, b;
  Linear() = default;
  Linear(Store& s, const std::string& name, std::int64_t in, std::int64_t out, double std = 0.02);
  at::Tensor operator()(const at::Tensor& x) const { return at::linear(x, w, b); }
};

struct LayerNorm {
  at::Tensor g, b;
  LayerNorm() = default;
  LayerNorm(Store& s, const std::string& name, std::int64_t d);
  at::Tensor operator()(const at::Tensor& x) const;
};

struct Embedding {
  at::Tensor w;
  std::int64_t rows = 0;
  Embedding() = default;
  Embedding(Store& s, const std::string& name, std::int64_t n, std::int64_t d);
  /// Indices are clamped into the table (positions or depths past the end share the last row).
  at::Tensor operator()(const at::Tensor& idx) const;
};

/// One pre-LN transformer block; `c` (B x 1 x W) is added after each layer norm.
struct Block {
  LayerNorm ln1, ln2;
  Linear qkv, proj, fc, out;
  int heads = 4;
  Block() = default;
  Block(Store& s, const std::string& name, std::int64_t w, int heads, int depth_scale);
  /// x B x T x W; mask: additive, broadcastable to B x H x T x T, or undefined.
  at::Tensor forward(const at::Tensor& x, const at::Tensor& c, const at::Tensor& mask) const;
  /// x B x 1 x W; writes this step's keys/values at `t` of the caches (B x H x cap x hw) and
  /// attends over 0..t.
  at::Tensor step(const at::Tensor& x, const at::Tensor& c, at::Tensor& kc, at::Tensor& vc, std::int64_t t) const;
};

/// Layers plus the final layer norm. `first_condition` is the index of its first layer in the
/// condition tensor (B x layers x W) of its model.
struct Stack {
  std::vector<Block> blocks;
  LayerNorm lnf;
  int first_condition = 0;
  Stack() = default;
  Stack(Store& s, const std::string& name, std::int64_t w, int layers, int heads, int first_condition);
  at::Tensor forward(const at::Tensor& x, const at::Tensor& cond, const at::Tensor& mask) const;
  at::Tensor step(const at::Tensor& x, const at::Tensor& cond, std::vector<at::Tensor>& kc, std::vector<at::Tensor>& vc,
                  std::int64_t t) const;
};

/// The condition MLP: normalised condition -> one W-vector per layer; a learned vector stands in
/// for "no condition".
struct Condition {
  Linear l1, l2;
  at::Tensor null_vec;  // layers x W
  std::int64_t layers = 0, width = 0;
  Condition() = default;
  Condition(Store& s, std::int64_t dim, std::int64_t w, std::int64_t layers);
  /// cond B x dim (normalised; may be undefined: all null), use_null B bool or undefined.
  at::Tensor operator()(const at::Tensor& cond, const at::Tensor& use_null, std::int64_t batch) const;
};

/// Additive causal mask T x T (0 on and below the diagonal, a large negative above).
at::Tensor causal_mask(std::int64_t t);
/// Additive key mask B x 1 x 1 x S from a boolean B x S (true = real).
at::Tensor key_mask(const at::Tensor& valid);

}  // namespace matgraph::models_detail
