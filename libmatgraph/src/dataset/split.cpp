// Splitting a graph at its switch nodes: one graph per branch combination (the seed, section 3.4).
#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "dataset/internal.hpp"

namespace matgraph {
namespace {

bool is_switch(const std::string& type) {
  return type == "switch" || type == "switch_grayscale" || type == "multi_switch" || type == "multi_switch_grayscale";
}

bool connected(const Graph& g, const std::string& node, const std::string& slot) {
  for (const Edge& e : g.edges())
    if (e.to_node == node && e.to_slot == slot) return true;
  return false;
}

// Replaces switch `node` by a direct connection from the source of its input `slot`.
void resolve(Graph& g, const std::string& node, const std::string& slot) {
  std::string src, src_slot;
  for (const Edge& e : g.edges())
    if (e.to_node == node && e.to_slot == slot) {
      src = e.from_node;
      src_slot = e.from_slot;
    }
  for (Edge& e : g.edges())
    if (e.from_node == node) {
      e.from_node = src;
      e.from_slot = src_slot;
    }
  g.remove_node(node);
}

}  // namespace

std::vector<SwitchInfo> switches_of(const Graph& g, const Registry& reg) {
  std::vector<SwitchInfo> out;
  for (const Node& n : g.nodes()) {
    if (!is_switch(n.type)) continue;
    const NodeType* t = reg.find(n.type);
    if (!t) continue;
    SwitchInfo s{n.id, {}};
    int count = 2;
    if (n.type.rfind("multi_", 0) == 0) {
      ParamValue v = n.param(*t, "input_number");
      count = v.values.empty() ? 2 : static_cast<int>(v.values[0]);
    }
    for (int i = 1; i <= count; ++i) {
      const std::string slot = fmt::format("input_{}", i);
      if (t->input_index(slot) >= 0 && connected(g, n.id, slot)) s.branches.push_back(slot);
    }
    if (!s.branches.empty()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<SplitGraph> split_switches(const Graph& g, const SplitOptions& opts, const Registry& reg) {
  const std::vector<SwitchInfo> sw = switches_of(g, reg);
  std::vector<std::vector<int>> combos;
  std::size_t total = 1;
  int kb = 1;
  for (const auto& s : sw) {
    total = std::min<std::size_t>(total * s.branches.size(), 1u << 20);
    kb = std::max(kb, static_cast<int>(s.branches.size()));
  }
  if (total <= static_cast<std::size_t>(std::max(opts.max_exhaustive, 1))) {
    for (std::size_t c = 0; c < total; ++c) {
      std::vector<int> pick;
      std::size_t r = c;
      for (const auto& s : sw) {
        pick.push_back(static_cast<int>(r % s.branches.size()));
        r /= s.branches.size();
      }
      combos.push_back(pick);
    }
  } else {
    // max(k_b, min_combinations) combinations; the first k_b of them show every branch of every
    // switch (in a shuffled pairing), the rest are drawn at random; repeats are skipped.
    const int want = std::max(kb, opts.min_combinations);
    dataset_detail::Rng rng(dataset_detail::mix(opts.seed, dataset_detail::fnv1a(g.name)));
    std::vector<std::vector<int>> perm;
    for (const auto& s : sw) {
      std::vector<int> p(s.branches.size());
      std::iota(p.begin(), p.end(), 0);
      for (std::size_t i = p.size(); i > 1; --i) std::swap(p[i - 1], p[rng.below(i)]);
      perm.push_back(p);
    }
    std::set<std::vector<int>> seen;
    for (int j = 0; j < kb; ++j) {
      std::vector<int> pick;
      for (std::size_t i = 0; i < sw.size(); ++i) pick.push_back(perm[i][static_cast<std::size_t>(j) % perm[i].size()]);
      if (seen.insert(pick).second) combos.push_back(pick);
    }
    for (int tries = 0; static_cast<int>(combos.size()) < want && tries < 1000; ++tries) {
      std::vector<int> pick;
      for (const auto& s : sw) pick.push_back(static_cast<int>(rng.below(s.branches.size())));
      if (seen.insert(pick).second) combos.push_back(pick);
    }
  }

  std::vector<SplitGraph> out;
  std::set<std::string> structures;
  for (const auto& pick : combos) {
    Graph h = g;
    std::vector<std::string> label;
    for (std::size_t i = 0; i < sw.size(); ++i) {
      const std::string& slot = sw[i].branches[static_cast<std::size_t>(pick[i])];
      if (sw.size() > 0) label.push_back(sw[i].node + "=" + slot);
      if (h.find(sw[i].node)) resolve(h, sw[i].node, slot);
    }
    clean_graph(h, reg);
    if (!check(h, reg).empty()) continue;  // a branch that does not make a valid graph on its own
    // A switch inside a branch another switch dropped makes no difference: keep one of each.
    std::string key = h.to_json(reg);
    if (!structures.insert(key).second) continue;
    out.push_back({std::move(h), fmt::format("{}", fmt::join(label, ","))});
  }
  return out;
}

}  // namespace matgraph
