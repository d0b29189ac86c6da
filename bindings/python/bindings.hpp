#pragma once
// Shared declarations of the `_core` module's translation units. The module is split so that only
// tensors.cpp pays for <torch/extension.h>; graph.cpp and module.cpp are torch-free.

#include <pybind11/pybind11.h>

#include <string>

#include "matgraph/graph.hpp"

namespace matgraph_py {

namespace py = pybind11;

using GraphClass = py::class_<matgraph::Graph>;

/// Binds matgraph::Graph and its editing, I/O and validation methods; returns the class so that
/// bind_tensors can add the evaluation methods to it.
GraphClass bind_graph(py::module_& m);

/// Binds everything that takes or returns tensors: Graph.parameters / evaluate / set_parameters,
/// evaluate_batch, render and the image functions.
void bind_tensors(py::module_& m, GraphClass& graph);

/// Binds the losses, the optimiser and the safetensors / plot helpers.
void bind_optim(py::module_& m);

/// Binds the encoders and the dataset pipeline (build_dataset, merge_datasets, _DatasetReader).
void bind_dataset(py::module_& m);

/// Binds the sequence area: Vocabulary, linearize, delinearize.
void bind_sequence(py::module_& m);

/// Binds the models and sampling areas: Model, train, sample, generate, generate_materials.
void bind_models(py::module_& m);

/// Binds the Substance importer: import_sbs and import_sbs_report.
void bind_sbs(py::module_& m);

}  // namespace matgraph_py
