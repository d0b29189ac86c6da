// Stage 1: the node sequence (flipped BFS order: depth never rises, by at most 1 per step; the
// outputs at depth 0, each at most once; stop only after them; node and slot budgets).
#include <fmt/format.h>

#include <algorithm>

#include "sampling/internal.hpp"

namespace matgraph::sampling_detail {

namespace {

// Per node type (vocabulary index): whether it is an output node, and its slot count.
struct TypeTable {
  std::vector<char> is_output;
  std::vector<int> slots_of;
};

TypeTable type_table(const Vocabulary& v, const Registry& reg) {
  const int T = v.num_types();
  TypeTable tt{std::vector<char>(static_cast<std::size_t>(T)), std::vector<int>(static_cast<std::size_t>(T))};
  for (int i = 0; i < T; ++i) {
    const NodeType& nt = reg.at(v.type_name(i));
    tt.is_output[static_cast<std::size_t>(i)] = !nt.output_usage.empty();
    tt.slots_of[static_cast<std::size_t>(i)] = static_cast<int>(nt.inputs.size() + nt.outputs.size());
  }
  return tt;
}

// The next node's depth (from the prefix, else sampled from `logits`, a row of D floats): first any
// depth up to max_depth, then the same depth or one less, and only less when just enough node
// budget is left to reach the outputs. A draft without a valid depth fails (and gets depth 0).
int choose_depth(Draft& d, int t, const float* logits, std::int64_t D, const ModelConfig& c, const SampleOptions& o) {
  const int cur = d.nodes.depths.back(), n = t;  // nodes emitted so far
  std::vector<char> allowed(static_cast<std::size_t>(D), 0);
  if (t == 0) {
    for (int x = 1; x < std::min<std::int64_t>(D, c.max_depth + 1); ++x) allowed[static_cast<std::size_t>(x)] = 1;
  } else if (cur == 0) {
    allowed[0] = 1;
  } else if (n + cur >= c.max_nodes) {
    allowed[static_cast<std::size_t>(cur - 1)] = 1;  // only just enough nodes left to reach the outputs
  } else {
    allowed[static_cast<std::size_t>(cur)] = 1;
    allowed[static_cast<std::size_t>(cur - 1)] = 1;
  }
  int nd = -1;
  const bool forced = d.prefix && t < static_cast<int>(d.prefix->node_types.size());
  if (forced) {
    nd = d.prefix->node_depths[static_cast<std::size_t>(t)];
    if (nd < 0 || nd >= D || !allowed[static_cast<std::size_t>(nd)])
      d.fail(fmt::format("node prefix position {}: depth {} breaks the order rules", t + 1, nd));
  } else {
    nd = nucleus(logits, allowed, o.top_p, o.temperature, d.rng);
  }
  if (nd < 0) d.fail(fmt::format("node {}: no valid depth", t));
  return std::max(nd, 0);
}

// What a draft's node sequence has used so far.
struct NodeBudget {
  char done = 0;
  int slots_used = 0;
  std::vector<char> used_outputs;  // per type
};

// The type of node t at depth nd (from the prefix, else sampled from `logits`, a row of V floats)
// within the node and slot budgets, each output type at most once, stop only at depth 0 after an
// output; appends it to the draft.
void choose_type(Draft& d, int t, int nd, const float* logits, const TypeTable& tt, const Vocabulary& v,
                 const ModelConfig& c, const SampleOptions& o, NodeBudget& nb) {
  const int T = v.num_types(), V = v.node_vocab();
  const int cur = d.nodes.depths.back();
  std::vector<char> allowed(static_cast<std::size_t>(V), 0);
  bool any_output = false;
  for (int i = 0; i < T; ++i) any_output = any_output || nb.used_outputs[static_cast<std::size_t>(i)];
  if (t < c.max_nodes)
    for (int i = 0; i < T; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      if ((nd == 0) != static_cast<bool>(tt.is_output[ii])) continue;
      if (tt.is_output[ii] && nb.used_outputs[ii]) continue;
      const int reserve = nd > 0 ? 2 * nd : 0;  // room for a chain down to the outputs
      if (nb.slots_used + tt.slots_of[ii] + reserve > c.max_slots) continue;
      allowed[ii] = 1;
    }
  if (nd == 0 && cur == 0 && any_output) allowed[static_cast<std::size_t>(v.node_stop())] = 1;
  int tok = -1;
  if (d.prefix && t < static_cast<int>(d.prefix->node_types.size())) {
    tok = d.prefix->node_types[static_cast<std::size_t>(t)];
    if (tok < 0 || tok >= V || !allowed[static_cast<std::size_t>(tok)]) {
      d.fail(fmt::format("node prefix position {}: token {} breaks the validity rules", t + 1, tok));
      nb.done = 1;
      return;
    }
  } else {
    tok = nucleus(logits, allowed, o.top_p, o.temperature, d.rng);
  }
  if (tok < 0) {
    d.fail(fmt::format("node {}: no valid node type (node or slot budget exhausted)", t));
    nb.done = 1;
    return;
  }
  d.nodes.types.push_back(tok);
  d.nodes.depths.push_back(tok == v.node_stop() ? 0 : nd);
  if (tok == v.node_stop()) {
    nb.done = 1;
    return;
  }
  nb.slots_used += tt.slots_of[static_cast<std::size_t>(tok)];
  if (tt.is_output[static_cast<std::size_t>(tok)]) nb.used_outputs[static_cast<std::size_t>(tok)] = 1;
}

}  // namespace

void sample_nodes(const Model& m, const at::Tensor& cond, Batch& b, const SampleOptions& o) {
  const Vocabulary& v = m.vocabulary();
  const ModelConfig& c = m.config();
  const TypeTable tt = type_table(v, Registry::global());
  const auto B = static_cast<std::int64_t>(b.size());
  const int cap = c.max_nodes + 2;
  DecodeState st = m.begin_nodes(cond, B, cap);
  const bool guide = cond.defined() && o.guidance != 1.0;
  DecodeState su = guide ? m.begin_nodes({}, B, cap) : DecodeState{};
  std::vector<NodeBudget> budget(b.size(),
                                 NodeBudget{0, 0, std::vector<char>(static_cast<std::size_t>(v.num_types()), 0)});
  for (Draft* d : b) {
    d->nodes.types = {v.node_start()};
    d->nodes.depths = {0};
  }
  for (int t = 0; t + 1 < cap; ++t) {
    bool any = false;
    NodeStepInput in;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Draft& d = *b[k];
      if (d.failed) budget[k].done = 1;
      any = any || !budget[k].done;
      in.type.push_back(budget[k].done ? v.node_stop() : d.nodes.types.back());
      in.depth.push_back(budget[k].done ? 0 : d.nodes.depths.back());
    }
    if (!any) break;
    at::Tensor h = m.step_nodes(st, in);
    at::Tensor hu = guide ? m.step_nodes(su, in) : at::Tensor();
    at::Tensor dl = guided(m.node_depth_logits(h), guide ? m.node_depth_logits(hu) : at::Tensor(), o.guidance);
    const auto D = dl.size(1);
    std::vector<int> next_depth(b.size(), 0);
    for (std::size_t k = 0; k < b.size(); ++k)
      if (!budget[k].done)
        next_depth[k] = choose_depth(*b[k], t, dl[static_cast<std::int64_t>(k)].data_ptr<float>(), D, c, o);
    at::Tensor tl = guided(m.node_type_logits(h, next_depth), guide ? m.node_type_logits(hu, next_depth) : at::Tensor(),
                           o.guidance);
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (budget[k].done) continue;
      if (b[k]->failed) {
        budget[k].done = 1;
        continue;
      }
      choose_type(*b[k], t, next_depth[k], tl[static_cast<std::int64_t>(k)].data_ptr<float>(), tt, v, c, o, budget[k]);
    }
  }
  for (Draft* d : b) {
    if (!d->failed && d->nodes.types.back() != v.node_stop())
      d->fail("node sequence did not end within the node budget");
    d->nodes.positions.clear();
    for (std::size_t p = 0; p < d->nodes.types.size(); ++p) d->nodes.positions.push_back(static_cast<int>(p));
  }
}

}  // namespace matgraph::sampling_detail
