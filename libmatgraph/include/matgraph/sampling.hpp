#pragma once
// matgraph sampling: new graphs from the three models (nodes, then edges, then parameters) with
// nucleus sampling and the validity rules applied while sampling, and generation from an image
// prompt (or none): sample, check, evaluate, render and rank by descriptor distance.
#include <ATen/ATen.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "matgraph/core.hpp"
#include "matgraph/eval.hpp"
#include "matgraph/graph.hpp"
#include "matgraph/models.hpp"
#include "matgraph/sequence.hpp"

namespace matgraph {

/// Tokens every sample must start with (the seed's autocompletion and, later, editing tools). Each
/// stage's prefix excludes its start token. `edges` is used only when `nodes` is complete (ends
/// with the stop token) and `params` only when `edges` is complete too; a prefix token that breaks
/// a validity rule is an error.
struct GraphPrefix {
  std::vector<int> node_types, node_depths;  ///< same length
  std::vector<int> edges;                    ///< slot-list pointers (in, out, in, out, ..., [1 = stop])
  std::vector<int> params;                   ///< parameter tokens
};

/// What prefix_of keeps of a graph: its node sequence (edges and parameters are sampled), its
/// structure (nodes and edges: new parameters are sampled), or everything.
enum class PrefixKeep { Nodes, Structure, All };

/// The prefix that keeps part of `g` (linearised with `vocab`). ValidationError when one of its
/// node types is not in the vocabulary.
MATGRAPH_API GraphPrefix prefix_of(const Graph& g, const Vocabulary& vocab, PrefixKeep keep);
/// "nodes", "structure" or "all"; Error otherwise.
MATGRAPH_API PrefixKeep prefix_keep_from_string(const std::string& s);

/// Seconds spent in each stage (summed over worker threads), for profiling.
struct SampleTimings {
  double nodes = 0.0, edges = 0.0, prune = 0.0, params = 0.0;
};

/// Settings of sample_graphs().
struct SampleOptions {
  int count = 30;
  std::uint64_t seed = 0;
  double top_p = 0.9;  ///< nucleus: keep the most likely tokens up to this probability
  double temperature = 1.0;
  /// Classifier-free guidance weight w of the structure (node and edge) stages, with a condition:
  /// every step's logits are unconditional + w x (conditional - unconditional), so w > 1 follows
  /// the prompt more closely (the models learned both through condition dropout); 1: plain
  /// conditional sampling. Cheap: the structure stages are a few percent of the sampling time.
  double guidance = 1.0;
  /// The same for the parameter stage, where it doubles the cost; negative: `guidance`.
  double param_guidance = 1.0;
  int batch = 32;  ///< samples decoded together
  /// One prefix for every sample, or one per sample (count entries); empty: none.
  std::vector<GraphPrefix> prefixes;
  /// When set, receives the time of each stage.
  SampleTimings* timings = nullptr;
};

/// One sampled graph. `ok` false when sampling ran into a dead end (no valid token left); the
/// graph is then empty and `error` says where.
struct SampledGraph {
  bool ok = false;
  std::string error;
  Graph graph;               ///< nodes "n<index>_<type>", unconnected nodes removed
  GraphSequences sequences;  ///< of the final graph (after the removal)
  int removed_nodes = 0;     ///< nodes that reached no output
};

/// Samples `count` graphs; the same seed gives the same graphs on every machine and for every
/// batch size (each sample has its own random stream). `condition`: one vector (dim) for every
/// sample, count x dim, or undefined for unconditional sampling. ModelError when the model lacks a
/// trained part or the condition has the wrong size.
MATGRAPH_API std::vector<SampledGraph> sample_graphs(const Model& model, const at::Tensor& condition,
                                                     const SampleOptions& opts = {});

/// Whether a graph is usable: it validates and its maps at `resolution` are finite and not all
/// constant. Returns an empty string, or why not.
MATGRAPH_API std::string check_generated(const Graph& g, int resolution = 128, Maps* maps = nullptr);

/// Settings of generate().
struct GenerateOptions {
  int count = 30;  ///< materials returned
  /// Usable graphs ranked to choose the `count` closest from (0: 2 x count with a prompt, count
  /// without one). More candidates, closer results, more time.
  int candidates = 0;
  int max_attempts = 0;  ///< graphs sampled at most (0: 3 x candidates)
  std::uint64_t seed = 0;
  double top_p = 0.9;
  double guidance = 1.0;        ///< classifier-free guidance with a prompt (SampleOptions::guidance)
  double param_guidance = 1.0;  ///< SampleOptions::param_guidance
  int batch = 32;
  int resolution = 256;       ///< of the returned maps and renders
  int rank_resolution = 128;  ///< of the check and of the renders compared with the prompt
  /// How candidates are ranked against a prompt:
  ///  - "embedding": cosine in the learned encoder's space between the prompt (image or text) and
  ///    each render (the seed's CLIP ranking; needs the learned encoder);
  ///  - "descriptor": squared distance of the model's condition vectors (image prompts: the
  ///    prompt's own; text prompts: the prior's prediction);
  ///  - "combined": the sum of each candidate's places in both orders (ties: embedding);
  ///  - "auto" (default): with the learned encoder, "combined" for image prompts and "embedding"
  ///    for text prompts (chosen by measurement, docs/encoder.md); without it "descriptor".
  std::string rank = "auto";
  /// Weights of the learned encoder used for text prompts and embedding ranking ("": embedded).
  std::string encoder_weights;
  /// Called after each sampled batch with (usable so far, sampled so far); false stops early.
  std::function<bool(int valid, int sampled)> progress;
};

/// A prompt: an image (3 x H x W sRGB in [0, 1], any size >= 16 px), a text, or neither
/// (unconditional). Both at once is an error.
struct Prompt {
  at::Tensor image;
  std::string text;
  bool empty() const { return !image.defined() && text.empty(); }
};

/// A generated material.
struct GeneratedMaterial {
  Graph graph;
  Maps maps;
  at::Tensor render;                   ///< 3 x R x R
  double distance = -1.0;              ///< the ranking's score, lower is closer (-1 without a prompt)
  double descriptor_distance = -1.0;   ///< squared distance of condition vectors (-1: not computed)
  double embedding_similarity = -2.0;  ///< cosine to the prompt in the learned space (-2: not computed)
  std::int64_t sample = 0;             ///< index among the sampled graphs
};

struct GenerateResult {
  std::vector<GeneratedMaterial> materials;      ///< closest to the prompt first (sampling order without one)
  int sampled = 0, invalid = 0, candidates = 0;  ///< candidates: usable graphs ranked
  std::vector<std::string> invalid_reasons;      ///< one per invalid sample
  std::string rank;                              ///< the ranking used ("" without a prompt)
  at::Tensor condition;                          ///< the condition the model sampled with (1 x dim; undefined: none)
  double sample_seconds = 0.0, evaluate_seconds = 0.0;
};

/// How many usable candidates generate() ranks and how many graphs it samples at most, for these
/// options with or without a prompt: {candidates, attempts}.
MATGRAPH_API std::pair<int, int> generate_budget(const GenerateOptions& opts, bool with_prompt);

/// Generates materials for an image prompt (3 x H x W sRGB in [0, 1], any size >= 16 px; undefined
/// for unconditional generation) with the model's encoder. EvalError for a bad image.
MATGRAPH_API GenerateResult generate(const Model& model, const at::Tensor& image, const GenerateOptions& opts = {});
/// The same for an image or text prompt. A text prompt conditions the model through the learned
/// encoder: its text embedding when the model is conditioned on the learned encoder, else the
/// learned encoder's prior into the model's condition space. EvalError for an unusable prompt
/// (an empty text, text that is not UTF-8, a bad image, both at once); ModelError when no
/// encoder can read the prompt for this model.
MATGRAPH_API GenerateResult generate(const Model& model, const Prompt& prompt, const GenerateOptions& opts = {});
/// "auto", "embedding", "descriptor", "combined"; Error naming them otherwise.
MATGRAPH_API void check_rank_name(const std::string& rank);

}  // namespace matgraph
