// prefix_of: the prefix that keeps a graph's nodes, or its nodes and edges, for sample_graphs.
#include <fmt/format.h>

#include "matgraph/sampling.hpp"

namespace matgraph {

GraphPrefix prefix_of(const Graph& g, const Vocabulary& vocab, PrefixKeep keep) {
  const GraphSequences s = linearize(g, vocab);
  GraphPrefix p;
  p.node_types.assign(s.nodes.types.begin() + 1, s.nodes.types.end());
  p.node_depths.assign(s.nodes.depths.begin() + 1, s.nodes.depths.end());
  if (keep == PrefixKeep::Structure || keep == PrefixKeep::All) p.edges.assign(s.edges.begin() + 1, s.edges.end());
  if (keep == PrefixKeep::All) p.params.assign(s.params.tokens.begin() + 1, s.params.tokens.end());
  return p;
}

PrefixKeep prefix_keep_from_string(const std::string& s) {
  if (s == "nodes") return PrefixKeep::Nodes;
  if (s == "structure") return PrefixKeep::Structure;
  if (s == "all") return PrefixKeep::All;
  throw Error(fmt::format("unknown prefix kind '{}' (nodes, structure, all)", s));
}

}  // namespace matgraph
