// A dataset split as sequences, and padded batches for teacher forcing.
#include "models/training_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "core/workers.hpp"
#include "matgraph/sequence.hpp"

namespace matgraph::models_detail {

std::vector<std::int64_t> choose_samples(std::int64_t size, std::int64_t max_samples, std::uint64_t seed) {
  std::vector<std::int64_t> all(static_cast<std::size_t>(size));
  std::iota(all.begin(), all.end(), 0);
  if (max_samples > 0 && max_samples < size) {
    std::mt19937_64 rng(seed ^ 0x5eed5a3bULL);
    std::shuffle(all.begin(), all.end(), rng);
    all.resize(static_cast<std::size_t>(max_samples));
    std::sort(all.begin(), all.end());
  }
  return all;
}

namespace {

struct Local {
  std::map<std::vector<int>, int> index;
  std::vector<Structure> structures;
  std::vector<SequenceSample> samples;
  std::int64_t skipped = 0;
};

void linearize_range(const Dataset& ds, const std::vector<std::int64_t>& which, std::size_t begin, std::size_t end,
                     const Model& model, Local& out) {
  const Vocabulary& vocab = model.vocabulary();
  const ModelConfig& cfg = model.config();
  for (std::size_t w = begin; w < end; ++w) {
    const std::int64_t i = which[w];
    DatasetSample s = ds.at(i);
    GraphSequences seq;
    try {
      seq = linearize(s.graph, vocab);
    } catch (const ValidationError&) {
      ++out.skipped;
      continue;
    }
    if (static_cast<int>(seq.params.tokens.size()) > cfg.max_param_tokens ||
        static_cast<int>(seq.nodes.types.size()) > cfg.max_nodes + 2 ||
        static_cast<int>(seq.slots.size()) > cfg.max_slots + 2) {
      ++out.skipped;
      continue;
    }
    std::vector<int> key = seq.nodes.types;
    key.insert(key.end(), seq.nodes.depths.begin(), seq.nodes.depths.end());
    key.push_back(-1);
    key.insert(key.end(), seq.edges.begin(), seq.edges.end());
    auto [it, fresh] = out.index.emplace(key, static_cast<int>(out.structures.size()));
    if (fresh) out.structures.push_back({seq.nodes, seq.slots, seq.edges});
    SequenceSample ss;
    ss.structure = it->second;
    ss.row = i;
    const ParamSequence& p = seq.params;
    const std::size_t T = p.tokens.size();
    ss.tok.resize(T);
    ss.key.resize(T);
    ss.vec.resize(T);
    ss.arr.resize(T);
    ss.node.resize(T);
    for (std::size_t t = 0; t < T; ++t) {
      ss.tok[t] = static_cast<std::int16_t>(p.tokens[t]);
      const int node = p.node_index[t];
      const int type = node >= 0 ? seq.nodes.types[static_cast<std::size_t>(node) + 1] : -1;
      ss.key[t] = static_cast<std::int16_t>(p.param_ids[t] >= 0 ? model.param_key(type, p.param_ids[t]) : 0);
      ss.vec[t] = static_cast<std::int16_t>(p.vector_index[t]);
      ss.arr[t] = static_cast<std::int16_t>(p.array_index[t]);
      ss.node[t] = static_cast<std::int16_t>(node + 1);
    }
    out.samples.push_back(std::move(ss));
  }
}

}  // namespace

SplitData prepare_split(const Dataset& ds, const std::vector<std::int64_t>& which, const Model& model) {
  const std::size_t n = which.size(), parts = n > 64 ? 2 : 1;
  std::vector<Local> locals(parts);
  core_detail::for_each_parallel(parts, static_cast<int>(parts), [&](std::size_t k) {
    linearize_range(ds, which, n * k / parts, n * (k + 1) / parts, model, locals[k]);
    return true;
  });
  SplitData out;
  std::map<std::vector<int>, int> index;
  for (Local& l : locals) {
    std::vector<int> remap(l.structures.size());
    for (const auto& [key, k] : l.index) {
      auto [it, fresh] = index.emplace(key, static_cast<int>(out.structures.size()));
      if (fresh) out.structures.push_back(std::move(l.structures[static_cast<std::size_t>(k)]));
      remap[static_cast<std::size_t>(k)] = it->second;
    }
    for (SequenceSample& s : l.samples) {
      s.structure = remap[static_cast<std::size_t>(s.structure)];
      out.samples.push_back(std::move(s));
    }
    out.skipped += l.skipped;
  }
  out.conditions = ds.conditions();
  return out;
}

std::int64_t sample_length(ModelPart part, const SplitData& data, std::int64_t i) {
  const SequenceSample& s = data.samples[static_cast<std::size_t>(i)];
  const Structure& st = data.structures[static_cast<std::size_t>(s.structure)];
  switch (part) {
    case ModelPart::Nodes: return static_cast<std::int64_t>(st.nodes.types.size());
    case ModelPart::Edges: return static_cast<std::int64_t>(st.edges.size() + st.slots.size() / 4);
    case ModelPart::Params: break;
  }
  return static_cast<std::int64_t>(s.tok.size());
}

namespace {

// Node part: types (a), depths (b) and positions (c); targets the next type and depth.
void fill_nodes(Batch& b, const std::vector<const Structure*>& st, std::int64_t B) {
  std::size_t T = 2;
  for (const auto* s : st) T = std::max(T, s->nodes.types.size());
  const auto TT = static_cast<std::int64_t>(T);
  b.a = at::zeros({B, TT}, at::kLong);
  b.b = at::zeros({B, TT}, at::kLong);
  b.c = at::arange(TT, at::kLong).unsqueeze(0).expand({B, TT}).contiguous();
  b.targets = at::full({B, TT - 1}, -100, at::kLong);
  b.targets2 = at::full({B, TT - 1}, -100, at::kLong);
  auto ta = b.a.accessor<std::int64_t, 2>(), da = b.b.accessor<std::int64_t, 2>();
  auto t1 = b.targets.accessor<std::int64_t, 2>(), t2 = b.targets2.accessor<std::int64_t, 2>();
  for (std::int64_t k = 0; k < B; ++k) {
    const NodeSequence& n = st[static_cast<std::size_t>(k)]->nodes;
    for (std::size_t t = 0; t < n.types.size(); ++t) {
      ta[k][static_cast<std::int64_t>(t)] = n.types[t];
      da[k][static_cast<std::int64_t>(t)] = n.depths[t];
      if (t > 0) {
        t1[k][static_cast<std::int64_t>(t) - 1] = n.types[t];
        t2[k][static_cast<std::int64_t>(t) - 1] = n.depths[t];
      }
    }
    b.count += static_cast<std::int64_t>(n.types.size()) - 1;
  }
}

// Edge part: the slot list (a, b) and the pointer sequence (c); targets the next pointer.
void fill_edges(Batch& b, const std::vector<const Structure*>& st, std::int64_t B) {
  std::vector<std::vector<SlotEntry>> slots;
  std::size_t T = 2;
  for (const auto* s : st) {
    slots.push_back(s->slots);
    T = std::max(T, s->edges.size());
  }
  std::tie(b.a, b.b) = slot_tensors(slots);
  const auto TT = static_cast<std::int64_t>(T);
  b.c = at::zeros({B, TT}, at::kLong);
  b.targets = at::full({B, TT - 1}, -100, at::kLong);
  auto pa = b.c.accessor<std::int64_t, 2>();
  auto t1 = b.targets.accessor<std::int64_t, 2>();
  for (std::int64_t k = 0; k < B; ++k) {
    const auto& e = st[static_cast<std::size_t>(k)]->edges;
    for (std::size_t t = 0; t < e.size(); ++t) {
      pa[k][static_cast<std::int64_t>(t)] = e[t];
      if (t > 0) t1[k][static_cast<std::int64_t>(t) - 1] = e[t];
    }
    b.count += static_cast<std::int64_t>(e.size()) - 1;
  }
}

// Parameter part: the graph (a, b, c) and per token its value, position, key, vector, array and
// node (d); targets the value tokens.
void fill_params(Batch& b, const std::vector<const Structure*>& st, std::int64_t B, const SplitData& data,
                 const std::vector<std::int64_t>& idx, const Vocabulary& vocab) {
  std::vector<const NodeSequence*> ns;
  std::vector<const std::vector<SlotEntry>*> sl;
  std::vector<const std::vector<int>*> es;
  std::size_t T = 2;
  for (std::size_t k = 0; k < st.size(); ++k) {
    ns.push_back(&st[k]->nodes);
    sl.push_back(&st[k]->slots);
    es.push_back(&st[k]->edges);
    T = std::max(T, data.samples[static_cast<std::size_t>(idx[k])].tok.size());
  }
  GraphTensors g = graph_tensors(ns, sl, es);
  b.a = g.nodes;
  b.b = g.node_mask;
  b.c = g.adjacency;
  const auto TT = static_cast<std::int64_t>(T);
  b.d = at::zeros({B, TT, 6}, at::kLong);
  b.targets = at::full({B, TT - 1}, -100, at::kLong);
  auto pa = b.d.accessor<std::int64_t, 3>();
  auto t1 = b.targets.accessor<std::int64_t, 2>();
  const int bins = vocab.bins(), array_end = vocab.param_array_end();
  for (std::int64_t k = 0; k < B; ++k) {
    const SequenceSample& s = data.samples[static_cast<std::size_t>(idx[static_cast<std::size_t>(k)])];
    for (std::size_t t = 0; t < s.tok.size(); ++t) {
      const auto tt = static_cast<std::int64_t>(t);
      pa[k][tt][0] = s.tok[t];
      pa[k][tt][1] = tt;
      pa[k][tt][2] = s.key[t];
      pa[k][tt][3] = s.vec[t];
      pa[k][tt][4] = s.arr[t];
      pa[k][tt][5] = s.node[t];
      // Separators and the stop token follow from the node types: nothing to predict there.
      if (t > 0 && (s.tok[t] < bins || s.tok[t] == array_end)) {
        t1[k][tt - 1] = s.tok[t];
        ++b.count;
      }
    }
  }
}

}  // namespace

Batch make_batch(ModelPart part, const SplitData& data, const std::vector<std::int64_t>& idx, const Vocabulary& vocab,
                 double dropout, std::uint64_t seed, const std::vector<ConditionBlockDropout>& blocks,
                 const at::Tensor& fill) {
  const auto B = static_cast<std::int64_t>(idx.size());
  Batch b;
  std::vector<std::int64_t> rows;
  std::vector<const Structure*> st;
  for (std::int64_t i : idx) {
    const SequenceSample& s = data.samples[static_cast<std::size_t>(i)];
    rows.push_back(s.row);
    st.push_back(&data.structures[static_cast<std::size_t>(s.structure)]);
  }
  b.condition = data.conditions.index_select(0, at::tensor(rows, at::kLong));
  b.use_null = at::zeros({B}, at::kBool);
  if (dropout > 0) {
    std::mt19937_64 rng(seed);
    std::bernoulli_distribution drop(dropout);
    auto u = b.use_null.accessor<bool, 1>();
    for (std::int64_t k = 0; k < B; ++k) u[k] = drop(rng);
  }
  if (!blocks.empty()) {
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    for (const ConditionBlockDropout& d : blocks) {
      std::bernoulli_distribution drop(d.p);
      for (std::int64_t k = 0; k < B; ++k)
        if (drop(rng))
          b.condition[k].narrow(0, d.begin, d.end - d.begin).copy_(fill.narrow(0, d.begin, d.end - d.begin));
    }
  }
  if (part == ModelPart::Nodes) fill_nodes(b, st, B);
  else if (part == ModelPart::Edges) fill_edges(b, st, B);
  else fill_params(b, st, B, data, idx, vocab);
  return b;
}

at::Tensor batch_loss(ModelPart part, const Model& model, const Batch& b) {
  auto ce = [](const at::Tensor& logits, const at::Tensor& targets) {
    return at::cross_entropy_loss(logits.reshape({-1, logits.size(-1)}), targets.reshape({-1}), {}, at::Reduction::Mean,
                                  -100);
  };
  switch (part) {
    case ModelPart::Nodes: {
      auto [types, depths] = model.forward_nodes(b.a, b.b, b.c, b.condition, b.use_null);
      return ce(types, b.targets) + ce(depths, b.targets2);
    }
    case ModelPart::Edges: return ce(model.forward_edges(b.a, b.b, b.c, b.condition, b.use_null), b.targets);
    case ModelPart::Params: break;
  }
  return ce(model.forward_params(b.a, b.b, b.c, b.d, b.condition, b.use_null), b.targets);
}

}  // namespace matgraph::models_detail
