#pragma once
// The `matgraph` command-line tool: one function per subcommand, each registered on the CLI11 app.
#include <ATen/core/Tensor.h>
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "matgraph/graph.hpp"

namespace matgraph::cli {

/// Registers `nodes [--json]`.
void add_nodes_command(CLI::App& app);
/// Registers `validate GRAPH`.
void add_validate_command(CLI::App& app);
/// Registers `render GRAPH -o DIR [--res N] [--seed S] [--format F]`.
void add_render_command(CLI::App& app);

/// Registers `import FILE.sbs -o GRAPH.json [--lenient]`.
void add_import_command(CLI::App& app);
/// Registers `corpus DIR -o REPORT_DIR [--res N]`.
void add_corpus_command(CLI::App& app);

/// Registers `optimize GRAPH --target IMG -o DIR [--steps N] [--res R] [--loss L] [--vgg-weights F] ...`.
void add_optimize_command(CLI::App& app);

/// Registers `dataset build | merge | stats`.
void add_dataset_command(CLI::App& app);

/// Registers `train --data DIR -o MODEL_DIR [--model M] [--epochs E] [--batch B] [--lr LR] [--resume] ...`.
void add_train_command(CLI::App& app);
/// Registers `encoder train --data DIR -o DIR [--steps N] [--batch B] [--resume] ...`.
void add_encoder_command(CLI::App& app);
/// Registers `retrieve (--image IMG | --text T) --data DS -n K -o DIR`.
void add_retrieve_command(CLI::App& app);
/// Registers `generate [--image IMG] [-n N] [--model DIR] [--seed S] -o DIR`.
void add_generate_command(CLI::App& app);

/// Loads a graph from .json, or imports it from .sbs (strict unless lenient; the import report's
/// substitutions are printed to stderr). Throws like Graph::load / load_sbs.
Graph load_any_graph(const std::string& path, bool lenient);

/// Writes a contact sheet of `images` (labelled) to `path` and returns, for the command's results
/// file, where each tile is and what it shows: [{"label", "shows", "x", "y", "size"}, ...], where
/// `shows` names the file the tile is a picture of (a material folder's render, a prompt, a .sbs).
nlohmann::ordered_json write_contact_sheet(const std::string& path, const std::vector<at::Tensor>& images, int columns,
                                           int gap, const std::vector<std::string>& labels,
                                           const std::vector<std::string>& shows);

}  // namespace matgraph::cli
