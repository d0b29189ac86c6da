// The seed's graph reformatting: keep the PBR outputs, prune what no longer reaches one, bypass
// levels in the normal branch; and the graph measures the filter and the split use.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dataset/internal.hpp"

namespace matgraph {
namespace dataset_detail {

bool is_pbr_usage(const std::string& u) {
  return u == "basecolor" || u == "normal" || u == "roughness" || u == "metallic";
}

double Rng::normal() {
  const double u1 = uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace dataset_detail

namespace {

using dataset_detail::is_pbr_usage;

const std::string& usage_of(const Node& n, const Registry& reg) {
  static const std::string none;
  const NodeType* t = reg.find(n.type);
  return t ? t->output_usage : none;
}

// Removes every node that does not reach a kept output; returns how many went.
int prune_unreachable(Graph& g, const Registry& reg) {
  std::set<std::string> live;
  std::vector<std::string> stack;
  for (const Node& n : g.nodes())
    if (is_pbr_usage(usage_of(n, reg))) stack.push_back(n.id);
  while (!stack.empty()) {
    std::string id = stack.back();
    stack.pop_back();
    if (!live.insert(id).second) continue;
    for (const Edge& e : g.edges())
      if (e.to_node == id && !live.count(e.from_node)) stack.push_back(e.from_node);
  }
  std::vector<std::string> dead;
  for (const Node& n : g.nodes())
    if (!live.count(n.id)) dead.push_back(n.id);
  for (const auto& id : dead) g.remove_node(id);
  return static_cast<int>(dead.size());
}

// The output usages each node reaches (following edges forward).
std::map<std::string, std::set<std::string>> reached_usages(const Graph& g, const Registry& reg) {
  std::map<std::string, std::set<std::string>> out;
  for (const Node& n : g.nodes()) {
    const std::string& u = usage_of(n, reg);
    if (u.empty()) continue;
    std::vector<std::string> stack{n.id};
    std::set<std::string> seen;
    while (!stack.empty()) {
      std::string id = stack.back();
      stack.pop_back();
      if (!seen.insert(id).second) continue;
      out[id].insert(u);
      for (const Edge& e : g.edges())
        if (e.to_node == id) stack.push_back(e.from_node);
    }
  }
  return out;
}

}  // namespace

CleanupStats clean_graph(Graph& g, const Registry& reg) {
  CleanupStats st;
  Graph work = g;
  std::vector<std::string> drop;
  for (const Node& n : work.nodes()) {
    const std::string& u = usage_of(n, reg);
    if (!u.empty() && !is_pbr_usage(u)) drop.push_back(n.id);
  }
  for (const auto& id : drop) work.remove_node(id);
  st.dropped_outputs = static_cast<int>(drop.size());
  bool any = false;
  for (const Node& n : work.nodes()) any = any || is_pbr_usage(usage_of(n, reg));
  if (!any)
    throw ValidationError(fmt::format("graph '{}' has no basecolor, normal, roughness or metallic output", g.name));
  st.pruned_nodes = prune_unreachable(work, reg);

  // Levels that only shape the normal map: connect their input straight to their consumers.
  for (;;) {
    auto reach = reached_usages(work, reg);
    const Node* victim = nullptr;
    const Edge* feed = nullptr;
    for (const Node& n : work.nodes()) {
      if (n.type != "levels") continue;
      auto it = reach.find(n.id);
      if (it == reach.end() || it->second != std::set<std::string>{"normal"}) continue;
      for (const Edge& e : work.edges())
        if (e.to_node == n.id) feed = &e;
      if (feed) {
        victim = &n;
        break;
      }
    }
    if (!victim) break;
    const std::string id = victim->id, src = feed->from_node, slot = feed->from_slot;
    for (Edge& e : work.edges())
      if (e.from_node == id) {
        e.from_node = src;
        e.from_slot = slot;
      }
    work.remove_node(id);
    ++st.pruned_normal_levels;
  }
  st.pruned_nodes += prune_unreachable(work, reg);
  g = std::move(work);
  return st;
}

GraphSize graph_size(const Graph& g, const Registry& reg) {
  GraphSize s;
  s.nodes = static_cast<int>(g.nodes().size());
  s.edges = static_cast<int>(g.edges().size());
  for (const Node& n : g.nodes())
    if (const NodeType* t = reg.find(n.type)) s.slots += static_cast<int>(t->inputs.size() + t->outputs.size());
  return s;
}

std::string topology_id(const Graph& g) {
  using dataset_detail::fnv1a;
  // Merkle hashes from the sources up: a node's hash covers its type and, per input slot, the hash
  // and output slot of what feeds it. Node ids never enter, so renaming or reordering is invisible.
  std::map<std::string, std::uint64_t> h;
  std::vector<int> order;
  try {
    order = topological_order(g);
  } catch (const Error&) {
    order.resize(g.nodes().size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  }
  for (int i : order) {
    const Node& n = g.nodes()[static_cast<std::size_t>(i)];
    std::vector<std::string> ins;
    for (const Edge& e : g.edges())
      if (e.to_node == n.id) {
        auto it = h.find(e.from_node);
        ins.push_back(fmt::format("{}<{:016x}:{}", e.to_slot, it == h.end() ? 0 : it->second, e.from_slot));
      }
    std::sort(ins.begin(), ins.end());
    std::uint64_t v = fnv1a(n.type);
    for (const auto& s : ins) v = fnv1a(s, fnv1a("|", v));
    h[n.id] = v;
  }
  std::vector<std::uint64_t> all;
  for (const auto& [id, v] : h) all.push_back(v);
  std::sort(all.begin(), all.end());
  std::uint64_t t = fnv1a("topology");
  for (std::uint64_t v : all) t = fnv1a(fmt::format("{:016x}", v), t);
  return fmt::format("{:016x}", t);
}

}  // namespace matgraph
