#pragma once
// Internal to the models area: the three networks. Each registers its tensors in its own Store
// under "nodes.", "edges." or "params.".
#include "matgraph/models.hpp"
#include "models/layers.hpp"

namespace matgraph::models_detail {

/// Table sizes shared by the networks, derived from the vocabulary and the config.
struct Tables {
  std::int64_t node_vocab = 0, param_vocab = 0, depths = 0, positions = 0, slot_ids = 0, slot_positions = 0,
               edge_positions = 0, param_positions = 0, param_keys = 0, vectors = 16, arrays = 66;
};

struct NodeNet {
  Store store;
  Condition cond;
  Embedding type, pos, depth, next_depth;
  Stack dec;
  Linear depth_head, type_head;
  NodeNet(const ModelConfig& c, const Tables& t, std::int64_t cond_dim, std::uint64_t seed);
  /// Input embeddings B x T x W.
  at::Tensor embed(const at::Tensor& types, const at::Tensor& depths, const at::Tensor& positions) const;
  at::Tensor type_logits(const at::Tensor& h, const at::Tensor& next_depth) const;
};

struct EdgeNet {
  Store store;
  Condition cond;
  Embedding stype, snode, sdepth, sid, spos;
  Stack enc;
  Linear slot_in, query;
  Embedding elem, next_elem, next_edge;
  Stack dec;
  EdgeNet(const ModelConfig& c, const Tables& t, std::int64_t cond_dim, std::uint64_t seed);
  /// Slot embeddings B x S x W from features B x S x 5 (condition already mapped).
  at::Tensor encode(const at::Tensor& slots, const at::Tensor& slot_mask, const at::Tensor& cond) const;
  /// Decoder inputs from chosen slot indices and their positions in the pointer sequence.
  at::Tensor embed(const at::Tensor& memory, const at::Tensor& pointers, const at::Tensor& positions) const;
  at::Tensor pointer_logits(const at::Tensor& h, const at::Tensor& memory, const at::Tensor& slot_mask) const;
};

struct ParamNet {
  Store store;
  Condition cond;
  Embedding ntype, ndepth, npos;
  Stack nenc;
  std::vector<Linear> gcn;
  Embedding tok, pos, key, vec, arr;
  Linear node_in;
  Stack dec;
  Linear head;
  ParamNet(const ModelConfig& c, const Tables& t, std::int64_t cond_dim, std::uint64_t seed);
  /// Node embeddings B x N x W: encoder over S_n plus the residual GCN over the adjacency.
  at::Tensor encode(const at::Tensor& nodes, const at::Tensor& node_mask, const at::Tensor& adjacency,
                    const at::Tensor& cond) const;
  /// Decoder input: token at t, auxiliaries (position, key, vector, array, node+1) of t + 1.
  at::Tensor embed(const at::Tensor& memory, const at::Tensor& tokens, const at::Tensor& next_aux) const;
};

}  // namespace matgraph::models_detail
