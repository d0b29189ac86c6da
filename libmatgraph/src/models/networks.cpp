// The node, edge and parameter networks.
#include "models/networks.hpp"

#include <cmath>

namespace matgraph::models_detail {

namespace {

/// Element of pointer-sequence position p: 2 for the start token, then 0 (input side) and 1
/// (output side) alternating; the edge index is (p - 1) / 2.
at::Tensor element_of(const at::Tensor& p) {
  return at::where(p == 0, at::full({}, 2, at::kLong), (p - 1).remainder(2));
}
at::Tensor edge_of(const at::Tensor& p) {
  return at::where(p == 0, at::zeros({}, at::kLong), at::floor_divide(p - 1, 2));
}

}  // namespace

NodeNet::NodeNet(const ModelConfig& c, const Tables& t, std::int64_t cond_dim, std::uint64_t seed)
    : store("nodes.", seed),
      cond(store, cond_dim, c.nodes.width, c.nodes.layers),
      type(store, "emb.type", t.node_vocab, c.nodes.width),
      pos(store, "emb.position", t.positions, c.nodes.width),
      depth(store, "emb.depth", t.depths, c.nodes.width),
      next_depth(store, "emb.next_depth", t.depths, c.nodes.width),
      dec(store, "decoder", c.nodes.width, c.nodes.layers, c.nodes.heads, 0),
      depth_head(store, "head.depth", c.nodes.width, t.depths),
      type_head(store, "head.type", c.nodes.width, t.node_vocab) {}

at::Tensor NodeNet::embed(const at::Tensor& types, const at::Tensor& depths, const at::Tensor& positions) const {
  return type(types) + depth(depths) + pos(positions);
}

at::Tensor NodeNet::type_logits(const at::Tensor& h, const at::Tensor& nd) const {
  return type_head(h + next_depth(nd));
}

EdgeNet::EdgeNet(const ModelConfig& c, const Tables& t, std::int64_t cond_dim, std::uint64_t seed)
    : store("edges.", seed + 1),
      cond(store, cond_dim, c.edges.width, c.slot_encoder_layers + c.edges.layers),
      stype(store, "slot.type", t.node_vocab, c.edges.width),
      snode(store, "slot.node", t.positions, c.edges.width),
      sdepth(store, "slot.depth", t.depths, c.edges.width),
      sid(store, "slot.id", t.slot_ids, c.edges.width),
      spos(store, "slot.position", t.slot_positions, c.edges.width),
      enc(store, "encoder", c.edges.width, c.slot_encoder_layers, c.edges.heads, 0),
      slot_in(store, "decoder.slot_in", c.edges.width, c.edges.width),
      query(store, "head.query", c.edges.width, c.edges.width),
      elem(store, "emb.element", 3, c.edges.width),
      next_elem(store, "emb.next_element", 3, c.edges.width),
      next_edge(store, "emb.next_edge", t.edge_positions, c.edges.width),
      dec(store, "decoder", c.edges.width, c.edges.layers, c.edges.heads, c.slot_encoder_layers) {}

at::Tensor EdgeNet::encode(const at::Tensor& s, const at::Tensor& mask, const at::Tensor& c) const {
  at::Tensor x = stype(s.select(2, 0)) + snode(s.select(2, 1)) + sdepth(s.select(2, 2)) + sid(s.select(2, 3)) +
                 spos(s.select(2, 4));
  return enc.forward(x, c, key_mask(mask));
}

at::Tensor EdgeNet::embed(const at::Tensor& memory, const at::Tensor& pointers, const at::Tensor& positions) const {
  const auto B = pointers.size(0), T = pointers.size(1), W = memory.size(2);
  at::Tensor chosen = at::gather(memory, 1, pointers.unsqueeze(-1).expand({B, T, W}));
  return slot_in(chosen) + elem(element_of(positions)) + next_elem(element_of(positions + 1)) +
         next_edge(edge_of(positions + 1));
}

at::Tensor EdgeNet::pointer_logits(const at::Tensor& h, const at::Tensor& memory, const at::Tensor& mask) const {
  at::Tensor logits =
      at::matmul(query(h), memory.transpose(1, 2)) * (1.0 / std::sqrt(static_cast<double>(memory.size(2))));
  return logits.masked_fill(mask.logical_not().unsqueeze(1), -std::numeric_limits<float>::infinity());
}

ParamNet::ParamNet(const ModelConfig& c, const Tables& t, std::int64_t cond_dim, std::uint64_t seed)
    : store("params.", seed + 2),
      cond(store, cond_dim, c.params.width, c.node_encoder_layers + c.params.layers),
      ntype(store, "node.type", t.node_vocab, c.params.width),
      ndepth(store, "node.depth", t.depths, c.params.width),
      npos(store, "node.position", t.positions, c.params.width),
      nenc(store, "encoder", c.params.width, c.node_encoder_layers, c.params.heads, 0),
      tok(store, "emb.token", t.param_vocab, c.params.width),
      pos(store, "emb.position", t.param_positions, c.params.width),
      key(store, "emb.key", t.param_keys, c.params.width),
      vec(store, "emb.vector", t.vectors, c.params.width),
      arr(store, "emb.array", t.arrays, c.params.width),
      node_in(store, "decoder.node_in", c.params.width, c.params.width),
      dec(store, "decoder", c.params.width, c.params.layers, c.params.heads, c.node_encoder_layers),
      head(store, "head.token", c.params.width, t.param_vocab) {
  for (int l = 0; l < c.gcn_layers; ++l)
    gcn.emplace_back(store, "gcn.layer" + std::to_string(l), c.params.width, c.params.width,
                     0.02 / std::sqrt(2.0 * c.gcn_layers));
}

at::Tensor ParamNet::encode(const at::Tensor& n, const at::Tensor& mask, const at::Tensor& adjacency,
                            const at::Tensor& c) const {
  at::Tensor h = nenc.forward(ntype(n.select(2, 0)) + ndepth(n.select(2, 1)) + npos(n.select(2, 2)), c, key_mask(mask));
  const auto N = n.size(1);
  at::Tensor a = adjacency.to(at::kFloat) + at::eye(N, at::kFloat).unsqueeze(0);
  at::Tensor inv = a.sum(-1).rsqrt();  // B x N
  at::Tensor norm = inv.unsqueeze(-1) * a * inv.unsqueeze(-2);
  for (const Linear& l : gcn) h = h + at::gelu(l(at::matmul(norm, h)), "tanh");
  return h;
}

at::Tensor ParamNet::embed(const at::Tensor& memory, const at::Tensor& tokens, const at::Tensor& next) const {
  const auto B = tokens.size(0), T = tokens.size(1), W = memory.size(2);
  at::Tensor node =
      at::gather(memory, 1, next.select(2, 4).clamp(0, memory.size(1) - 1).unsqueeze(-1).expand({B, T, W}));
  return tok(tokens) + pos(next.select(2, 0)) + key(next.select(2, 1)) + vec(next.select(2, 2)) +
         arr(next.select(2, 3)) + node_in(node);
}

}  // namespace matgraph::models_detail
