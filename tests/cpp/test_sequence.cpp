#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "matgraph/dataset.hpp"
#include "matgraph/sequence.hpp"
#include "support.hpp"

using namespace matgraph;
namespace fs = std::filesystem;

namespace {

// Every split graph of a set of base graphs, cleaned: what a dataset holds.
std::vector<Graph> split_graphs(const std::vector<BaseGraph>& bases) {
  std::vector<Graph> out;
  for (const auto& b : bases) {
    Graph g = b.graph;
    try {
      clean_graph(g);
    } catch (const ValidationError&) {
      continue;
    }
    for (auto& s : split_switches(g)) out.push_back(std::move(s.graph));
  }
  return out;
}

// Structure identical and every parameter element within half a bin (exact for direct values).
void check_round_trip(const Graph& g, const Vocabulary& v) {
  GraphSequences s = linearize(g, v);
  Graph back = delinearize(s.nodes, s.edges, s.params, v);
  REQUIRE(back.nodes().size() == g.nodes().size());
  CHECK(back.edges().size() == g.edges().size());
  CHECK(topology_id(back) == topology_id(g));
  CHECK(check(back).empty());
  for (std::size_t k = 0; k < s.order.size(); ++k) {
    const Node& a = g.nodes()[static_cast<std::size_t>(s.order[k])];
    const Node& b = back.nodes()[k];
    REQUIRE(a.type == b.type);
    const NodeType& t = Registry::global().at(a.type);
    for (const ParamDef& d : t.params) {
      const ParamValue va = a.param(t, d.name), vb = b.param(t, d.name);
      INFO("node " << a.id << " (" << a.type << ") parameter " << d.name);
      REQUIRE(va.values.size() == vb.values.size());
      for (std::size_t i = 0; i < va.values.size(); ++i) {
        const int col = d.type == ParamType::FloatArray ? static_cast<int>(i % static_cast<std::size_t>(d.width))
                                                        : static_cast<int>(i);
        const Vocabulary::Range r = v.range(t.name, d.name, col);
        const double tol = r.direct ? 0.0 : 0.5 * (r.max - r.min) / v.bins() + 1e-9 * (1.0 + std::abs(va.values[i]));
        CHECK(std::abs(va.values[i] - vb.values[i]) <= (d.type == ParamType::Int && !r.direct ? tol + 0.5 : tol));
      }
    }
  }
}

}  // namespace

TEST_CASE("node order, depths and the slot list follow the seed", "[sequence]") {
  Graph g = mgtest::example("bricks");
  clean_graph(g);
  Vocabulary v = Vocabulary::fit({g});
  CHECK(v.num_types() > 0);
  CHECK(v.node_start() == v.num_types());
  CHECK(v.param_vocab() == 128 + 4);
  SequenceOptions bfs;
  bfs.flipped = false;
  GraphSequences fwd = linearize(g, v, bfs), flip = linearize(g, v);
  const std::size_t n = g.nodes().size();
  REQUIRE(fwd.nodes.types.size() == n + 2);
  CHECK(fwd.nodes.types.front() == v.node_start());
  CHECK(fwd.nodes.types.back() == v.node_stop());
  // BFS from the outputs: the basecolor output first, depths never falling; flipped: the reverse.
  CHECK(v.type_name(fwd.nodes.types[1]) == "output_basecolor");
  for (std::size_t p = 2; p + 1 < fwd.nodes.depths.size(); ++p) {
    CHECK(fwd.nodes.depths[p] >= fwd.nodes.depths[p - 1]);
    CHECK(fwd.nodes.depths[p] <= fwd.nodes.depths[p - 1] + 1);
  }
  std::vector<int> rev(fwd.order.rbegin(), fwd.order.rend());
  CHECK(flip.order == rev);
  CHECK(flip.nodes.depths[n] == 0);  // the flipped order ends at the outputs
  // Slot list: start, stop, then per node its outputs and inputs (inputs offset by max outputs).
  REQUIRE(flip.slots.size() >= 2);
  CHECK(flip.slots[0].type == v.node_start());
  CHECK(flip.slots[1].type == v.node_stop());
  std::size_t expected = 2;
  for (int i : flip.order) {
    const NodeType& t = Registry::global().at(g.nodes()[static_cast<std::size_t>(i)].type);
    expected += t.inputs.size() + t.outputs.size();
  }
  CHECK(flip.slots.size() == expected);
  for (const auto& s : flip.slots)
    if (s.is_input) CHECK(s.slot_id >= v.max_outputs());
  // Edges: start, pairs (input slot, output slot), stop.
  CHECK(flip.edges.front() == 0);
  CHECK(flip.edges.back() == 1);
  CHECK(flip.edges.size() == 2 * g.edges().size() + 2);
  for (std::size_t i = 1; i + 1 < flip.edges.size(); i += 2) {
    CHECK(flip.slots[static_cast<std::size_t>(flip.edges[i])].is_input);
    CHECK_FALSE(flip.slots[static_cast<std::size_t>(flip.edges[i + 1])].is_input);
  }
  // Parameters: start, one separator per node, stop; all auxiliary sequences as long.
  const auto& p = flip.params;
  CHECK(p.tokens.front() == v.param_start());
  CHECK(p.tokens.back() == v.param_stop());
  CHECK(std::count(p.tokens.begin(), p.tokens.end(), v.param_separator()) == static_cast<long>(n));
  for (const auto* aux : {&p.param_ids, &p.vector_index, &p.array_index, &p.node_index, &p.positions})
    CHECK(aux->size() == p.tokens.size());
}

TEST_CASE("quantisation: 128 bins, decoded to bin centres, integers direct where they fit", "[sequence]") {
  Vocabulary v;
  Vocabulary::Range r{0.0, 2.0, false};
  CHECK(v.quantize(0.0, r) == 0);
  CHECK(v.quantize(2.0, r) == 127);
  CHECK(v.quantize(1.0, r) == 64);
  CHECK(v.dequantize(0, r) == Approx(0.5 / 128 * 2.0));
  for (double x = 0.0; x <= 2.0; x += 0.013)
    CHECK(std::abs(v.dequantize(v.quantize(x, r), r) - x) <= 1.0 / 128 + 1e-12);
  CHECK(v.quantize(-5.0, r) == 0);  // clamped
  Vocabulary::Range d{3.0, 10.0, true};
  CHECK(v.quantize(7.0, d) == 4);
  CHECK(v.dequantize(4, d) == 7.0);
  Vocabulary::Range flat{0.4, 0.4, false};
  CHECK(v.dequantize(v.quantize(0.4, flat), flat) == 0.4);
}

TEST_CASE("the vocabulary saves and loads, and refuses what it cannot read", "[sequence]") {
  std::vector<Graph> graphs;
  for (const auto& name : mgtest::example_names()) {
    Graph g = mgtest::example(name);
    clean_graph(g);
    graphs.push_back(g);
  }
  Vocabulary v = Vocabulary::fit(graphs);
  Vocabulary back = Vocabulary::from_json(v.to_json());
  CHECK(back == v);
  CHECK(back.type_id("output_basecolor") == v.type_id("output_basecolor"));
  CHECK_THROWS_AS(Vocabulary::from_json("{}"), ParseError);
  CHECK_THROWS_AS(Vocabulary::from_json("not json"), ParseError);
  std::string newer = v.to_json();
  newer.replace(newer.find("\"version\":1"), 11, "\"version\":99");
  CHECK_THROWS_WITH(Vocabulary::from_json(newer), Catch::Contains("newer"));
  // A type outside the vocabulary cannot be linearised.
  Graph other;
  other.add_node("w", "white_noise");
  other.add_node("out", "output_roughness");
  other.connect("w", "output", "out", "input");
  CHECK_THROWS_WITH(linearize(other, v), Catch::Contains("not in the vocabulary"));
}

TEST_CASE("malformed sequences are refused at the first bad token", "[sequence]") {
  Graph g = mgtest::example("wood");
  clean_graph(g);
  Vocabulary v = Vocabulary::fit({g});
  GraphSequences s = linearize(g, v);
  auto bad_nodes = s.nodes;
  bad_nodes.types.back() = 0;
  CHECK_THROWS_WITH(delinearize(bad_nodes, s.edges, s.params, v), Catch::Contains("stop token"));
  auto bad_edges = s.edges;
  bad_edges[1] = 999;
  CHECK_THROWS_WITH(delinearize(s.nodes, bad_edges, s.params, v), Catch::Contains("outside the slot list"));
  bad_edges = s.edges;
  std::swap(bad_edges[1], bad_edges[2]);
  CHECK_THROWS_WITH(delinearize(s.nodes, bad_edges, s.params, v), Catch::Contains("not an input"));
  auto bad_params = s.params;
  bad_params.tokens.erase(bad_params.tokens.begin() + 3);
  CHECK_THROWS_AS(delinearize(s.nodes, s.edges, bad_params, v), ValidationError);
  bad_params = s.params;
  bad_params.tokens[1] = 5;  // a value where the first separator belongs
  CHECK_THROWS_WITH(delinearize(s.nodes, s.edges, bad_params, v), Catch::Contains("position 1"));
}

TEST_CASE("every split graph of the base-graph library survives the sequence round trip", "[sequence][dataset]") {
  auto graphs = split_graphs(load_base_graphs({mgtest::source_path("libmatgraph/data/base_graphs")}));
  for (const auto& name : mgtest::example_names()) {
    Graph g = mgtest::example(name);
    clean_graph(g);
    graphs.push_back(g);
  }
  REQUIRE(graphs.size() > 40);
  Vocabulary v = Vocabulary::fit(graphs);
  for (const Graph& g : graphs) {
    INFO(g.name);
    check_round_trip(g, v);
  }
}

TEST_CASE("every graph of the research corpus survives the sequence round trip", "[sequence][corpus]") {
  const fs::path corpus = fs::path(MATGRAPH_SOURCE_DIR) / ".." / "shared" / "corpus" / "sbs";
  if (!fs::exists(corpus)) {
    WARN("the research corpus is not at " << corpus.string() << ": skipped");
    return;
  }
  auto graphs = split_graphs(load_base_graphs({corpus.string()}));
  REQUIRE(graphs.size() > 50);
  Vocabulary v = Vocabulary::fit(graphs);
  for (const Graph& g : graphs) {
    INFO(g.name);
    check_round_trip(g, v);
  }
}
