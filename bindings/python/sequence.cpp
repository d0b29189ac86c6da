// Python bindings of the sequence area: the vocabulary, linearize and delinearize (torch-free).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "matgraph/sequence.hpp"

namespace matgraph_py {

namespace {

std::vector<int> ints(const py::dict& d, const char* key) {
  if (!d.contains(key)) throw py::key_error(std::string("sequences: missing '") + key + "'");
  return d[key].cast<std::vector<int>>();
}

}  // namespace

void bind_sequence(py::module_& m) {
  using matgraph::Vocabulary;
  py::class_<Vocabulary>(m, "Vocabulary", "Node-type tokens and parameter quantisation ranges (docs/sequences.md).")
      .def_static(
          "fit", [](const std::vector<matgraph::Graph>& graphs, int bins) { return Vocabulary::fit(graphs, bins); },
          py::arg("graphs"), py::arg("bins") = 128, "Fits the types and ranges on cleaned graphs.")
      .def_static("from_json", &Vocabulary::from_json, py::arg("text"), "Parses a vocabulary written by to_json.")
      .def("to_json", &Vocabulary::to_json, "The vocabulary as JSON text (as a model folder stores it).")
      .def_property_readonly("types", &Vocabulary::types, "The node type names, in token order.")
      .def_property_readonly("bins", &Vocabulary::bins, "Quantisation bins of every continuous parameter.")
      .def_property_readonly("node_vocab", &Vocabulary::node_vocab, "Node tokens: types, start, stop.")
      .def_property_readonly("param_vocab", &Vocabulary::param_vocab,
                             "Parameter tokens: bins, separator, array end, start, stop.")
      .def_property_readonly("max_outputs", &Vocabulary::max_outputs, "The most output slots of any node type.")
      .def("type_id", &Vocabulary::type_id, py::arg("type"), "The type id (token) of a node type name, or -1.")
      .def("__eq__", &Vocabulary::operator==, py::arg("other"))
      .def("__repr__", [](const Vocabulary& v) {
        return "<matgraph.Vocabulary " + std::to_string(v.num_types()) + " types, " + std::to_string(v.bins()) +
               " bins>";
      });
  m.def(
      "linearize",
      [](const matgraph::Graph& g, const Vocabulary& v, bool flipped) {
        matgraph::SequenceOptions o;
        o.flipped = flipped;
        matgraph::GraphSequences s = matgraph::linearize(g, v, o);
        py::dict nodes, params, out;
        nodes["types"] = s.nodes.types;
        nodes["depths"] = s.nodes.depths;
        nodes["positions"] = s.nodes.positions;
        params["tokens"] = s.params.tokens;
        params["param_ids"] = s.params.param_ids;
        params["vector_index"] = s.params.vector_index;
        params["array_index"] = s.params.array_index;
        params["node_index"] = s.params.node_index;
        params["positions"] = s.params.positions;
        py::list slots;
        for (const auto& e : s.slots) {
          py::dict d;
          d["type"] = e.type;
          d["node"] = e.node;
          d["depth"] = e.depth;
          d["slot_id"] = e.slot_id;
          d["is_input"] = e.is_input;
          slots.append(d);
        }
        out["order"] = s.order;
        out["nodes"] = nodes;
        out["slots"] = slots;
        out["edges"] = s.edges;
        out["params"] = params;
        return out;
      },
      py::arg("graph"), py::arg("vocab"), py::arg("flipped") = true,
      "The graph's node, slot, edge and parameter sequences as a dict of int lists (docs/sequences.md).");
  m.def(
      "delinearize",
      [](const py::dict& s, const Vocabulary& v) {
        py::dict nd = s["nodes"].cast<py::dict>(), pd = s["params"].cast<py::dict>();
        matgraph::NodeSequence n;
        n.types = ints(nd, "types");
        if (nd.contains("depths")) n.depths = ints(nd, "depths");
        n.positions.resize(n.types.size());
        matgraph::ParamSequence p;
        p.tokens = ints(pd, "tokens");
        return matgraph::delinearize(n, s["edges"].cast<std::vector<int>>(), p, v);
      },
      py::arg("sequences"), py::arg("vocab"),
      "A graph from the dict linearize returns (only nodes.types, edges and params.tokens are read).");
}

}  // namespace matgraph_py
