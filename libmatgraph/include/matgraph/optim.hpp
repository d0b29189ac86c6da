#pragma once
// matgraph optim: MATch-style fitting of a graph's parameters to a target image by gradient descent
// through evaluation and render (Adam in a normalised [0, 1] space), with an optional search over a
// few discrete parameters (random seeds, tiling counts) between gradient phases.

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "matgraph/eval.hpp"
#include "matgraph/losses.hpp"
#include "matgraph/render.hpp"

namespace matgraph {

/// Where an optimisation stands; passed to OptimizeOptions::progress after every step.
struct OptimizeProgress {
  int step = 0;            ///< steps done (1-based after the first)
  int steps = 0;           ///< steps planned
  double loss = 0.0;       ///< loss of this step
  double best_loss = 0.0;  ///< lowest loss so far
  double learning_rate = 0.0;
  double elapsed_s = 0.0;
};

/// Optimisation settings.
struct OptimizeOptions {
  int steps = 300;               ///< gradient steps at most (all phases together)
  int resolution = 256;          ///< evaluation and render size (power of two, 16..4096)
  double learning_rate = 0.01;   ///< Adam step in the normalised space; cosine decay to 10 % of it
  std::string loss = "default";  ///< a make_loss name
  LossOptions loss_options;      ///< VGG weights and the loss seed
  /// Stops when the smoothed loss has not improved by `min_improvement` (relative) for this many
  /// steps; 0 disables early stopping.
  int patience = 60;
  double min_improvement = 1e-3;
  /// Discrete search rounds between gradient phases (the steps split into rounds + 1 phases); each
  /// round tries new random seeds and neighbouring tiling counts and keeps what lowers the loss.
  int search_rounds = 0;
  int search_candidates = 4;  ///< candidate values per searched parameter and round
  /// Discrete parameters the search may change ("node/param"); empty: every node's randomseed and
  /// integer parameters named like tiling counts (tiling, amount, count, number, ...).
  std::vector<std::string> search_parameters;
  /// Parameters ("node/param") left unchanged by gradient descent; every other continuous one moves.
  std::vector<std::string> frozen;
  std::int64_t seed = 0;                   ///< seeds the search and the loss
  std::optional<std::int64_t> graph_seed;  ///< evaluation seed override (EvalOptions::seed)
  RenderOptions render;
  /// Called after every step; returning false stops the optimisation (the best result so far is kept).
  std::function<bool(const OptimizeProgress&)> progress;
};

/// What an optimisation produced.
struct OptimizeResult {
  Graph graph;                 ///< the input graph with the best parameters found
  std::vector<double> losses;  ///< the loss of every step
  double initial_loss = 0.0;   ///< loss of the input graph
  double best_loss = 0.0;      ///< loss of `graph` (its step's, or a search's evaluation)
  int best_step = 0;
  int steps = 0;                        ///< gradient steps run
  bool early_stopped = false;           ///< stopped by patience
  bool cancelled = false;               ///< stopped by the progress callback
  std::vector<std::string> parameters;  ///< the continuous parameters optimised ("node/param")
  std::vector<std::string> search_log;  ///< accepted discrete changes, "node/param: old -> new (loss)"
  double seconds = 0.0;
};

/// The target as the optimiser uses it: centred square crop resized to `resolution`, 3 channels,
/// batch 1 (from C x H x W or 1 x C x H x W, C = 1, 3 or 4, values in [0, 1]). EvalError otherwise.
MATGRAPH_API at::Tensor prepare_target(const at::Tensor& image, int resolution);

/// Fits `graph`'s continuous parameters so that its render matches `target` (any size; see
/// prepare_target). ValidationError for an invalid graph, EvalError for bad options or target,
/// ModelError for a VGG loss without usable weights.
MATGRAPH_API OptimizeResult optimize(const Graph& graph, const at::Tensor& target, const OptimizeOptions& opts = {},
                                     const Registry& reg = Registry::global());

/// A copy of `graph` whose continuous parameters (all but `frozen`) moved by a uniform offset in
/// [-amount, amount] of their range each (of 2 max(|v|, 1) for ranges wider than that: rotations,
/// offsets), clamped to the range; deterministic for a seed. For
/// parameter-recovery experiments: optimise the perturbed graph back towards the original's render.
MATGRAPH_API Graph perturb_parameters(const Graph& graph, double amount, std::int64_t seed = 0,
                                      const std::vector<std::string>& frozen = {},
                                      const Registry& reg = Registry::global());

/// The mean absolute difference of two graphs' continuous parameters in the normalised [0, 1] space
/// (each element relative to its range); graphs must have the same nodes. EvalError otherwise.
MATGRAPH_API double parameter_distance(const Graph& a, const Graph& b, const Registry& reg = Registry::global());

}  // namespace matgraph
