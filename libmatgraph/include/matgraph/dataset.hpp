#pragma once
// matgraph dataset pipeline (the seed's section 3.4): base graphs from .sbs files and the project's
// own JSON graphs -> clean-up -> switch splitting -> size filter -> parameter augmentation ->
// evaluation and render -> de-duplication -> condition vectors and captions -> sharded storage.
// docs/dataset.md describes the steps and the on-disk format.
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "matgraph/core.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/graph.hpp"

namespace matgraph {

struct Maps;

// ---------------------------------------------------------------------------------------------
// Base graphs
// ---------------------------------------------------------------------------------------------

/// One artist graph the dataset starts from.
struct BaseGraph {
  std::string id;        ///< unique in a dataset: the file stem ("brick_wall_clean")
  std::string source;    ///< the file it came from
  std::string category;  ///< the graph's metadata "category", else inferred from its name
  std::vector<std::string> tags;
  bool lenient = false;  ///< an .sbs that imported only with fallbacks
  Graph graph;
};

/// A base graph that could not be used, and why.
struct SourceProblem {
  std::string path, message;
};

/// Loads every `.json` graph and `.sbs` package found in the given folders (recursively, sorted by
/// path) or files. `.sbs` files are imported strictly, then leniently (`lenient_sbs`) when strict
/// import fails. Files that cannot be used are listed in `problems` (never thrown); IoError if a
/// path does not exist. Ids clash when two sources share a file stem: later ones get "-2", "-3".
MATGRAPH_API std::vector<BaseGraph> load_base_graphs(const std::vector<std::string>& paths,
                                                     std::vector<SourceProblem>* problems = nullptr,
                                                     bool lenient_sbs = true);

/// The category for a graph name by keywords ("rusty_metal_plate" -> "metal"), "other" if none.
MATGRAPH_API std::string infer_category(const std::string& name);

// ---------------------------------------------------------------------------------------------
// Clean-up, switch splitting, size
// ---------------------------------------------------------------------------------------------

/// What clean_graph removed.
struct CleanupStats {
  int dropped_outputs = 0;       ///< output nodes other than basecolor, normal, roughness, metallic
  int pruned_nodes = 0;          ///< nodes that fed only dropped outputs (or nothing)
  int pruned_normal_levels = 0;  ///< levels nodes bypassed in the normal branch
};

/// The seed's reformatting, in place: keeps only the four PBR output nodes, removes back to front
/// every node that no longer reaches one, and bypasses `levels` nodes whose output reaches only the
/// normal output (their input goes straight to their consumers). ValidationError if no PBR output
/// is left; the graph is left as it was in that case.
MATGRAPH_API CleanupStats clean_graph(Graph& g, const Registry& reg = Registry::global());

/// A switch node and the number of branches it can take (connected candidate inputs).
struct SwitchInfo {
  std::string node;
  std::vector<std::string> branches;  ///< the input slots that can be chosen, in order
};

/// The switch nodes (`switch`, `switch_grayscale`, `multi_switch`, `multi_switch_grayscale`) of a
/// graph with their choosable branches, in node order.
MATGRAPH_API std::vector<SwitchInfo> switches_of(const Graph& g, const Registry& reg = Registry::global());

/// Settings of split_switches.
struct SplitOptions {
  /// With several switches, at least max(k_b, min_combinations) combinations are taken, k_b the
  /// largest branch count (the seed), each branch of every switch appearing at least once.
  int min_combinations = 5;
  /// All combinations are taken when there are at most this many.
  int max_exhaustive = 8;
  std::uint64_t seed = 0;  ///< for sampling combinations
};

/// One graph of a split: switches replaced by direct connections, unreachable nodes removed.
struct SplitGraph {
  Graph graph;
  std::string label;  ///< "node=input_2,other=input_1" ("" for a graph without switches)
};

/// Splits a graph at its switches: one graph per chosen branch combination (see SplitOptions).
/// Combinations that give structurally identical graphs are kept once. A graph without switches
/// gives itself. The graphs are cleaned (clean_graph) after the switches are resolved.
MATGRAPH_API std::vector<SplitGraph> split_switches(const Graph& g, const SplitOptions& opts = {},
                                                    const Registry& reg = Registry::global());

/// Node, edge and slot counts (slots: every input and output slot of every node, as the seed).
struct GraphSize {
  int nodes = 0, edges = 0, slots = 0;
};
MATGRAPH_API GraphSize graph_size(const Graph& g, const Registry& reg = Registry::global());

/// The seed's limits on a graph.
struct GraphLimits {
  int max_nodes = 80, max_edges = 200, max_slots = 210;
  bool admits(const GraphSize& s) const { return s.nodes <= max_nodes && s.edges <= max_edges && s.slots <= max_slots; }
};

/// A 16-hex-digit id of a graph's structure: node types and connections, independent of node ids,
/// node order and parameter values. Graphs with equal ids have the same topology.
MATGRAPH_API std::string topology_id(const Graph& g);

// ---------------------------------------------------------------------------------------------
// Parameter augmentation
// ---------------------------------------------------------------------------------------------

/// Per-parameter statistics across a set of graphs: for every (node type, parameter, element) the
/// number of graphs that use it, mean and standard deviation of their values (the seed's sigma_p).
class MATGRAPH_API ParamStatistics {
 public:
  struct Entry {
    std::int64_t count = 0;
    double mean = 0.0, std = 0.0;
  };
  /// Adds every continuous and integer parameter value of every node (values set and defaults
  /// alike: both are the artist's choice).
  void add(const Graph& g, const Registry& reg = Registry::global());
  /// The statistics of one element (element: vector component, or record column for arrays);
  /// nullopt when no graph used it.
  std::optional<Entry> find(const std::string& type, const std::string& param, int element) const;
  std::size_t size() const { return acc_.size(); }
  /// JSON object {"type/param/element": [count, mean, std], ...}; from_json reads it back (ParseError).
  std::string to_json() const;
  static ParamStatistics from_json(const std::string& text);

 private:
  struct Acc {
    std::int64_t n = 0;
    double sum = 0.0, sum2 = 0.0;
  };
  std::map<std::string, Acc> acc_;
};

/// Settings of augment (the seed's values are the defaults).
struct AugmentOptions {
  double alpha_float = 0.06, beta_float = 0.2;  ///< floats: Uniform((1 +- alpha) v) / Normal(v, beta sigma)
  double alpha_int = 0.06, beta_int = 0.5;      ///< integers, rounded
  /// Statistics from fewer graphs than this (or a zero spread) are unreliable: use the uniform rule.
  std::int64_t min_count = 5;
};

/// A variation of a graph: every float and integer parameter (not enums, bools or `randomseed`)
/// drawn around the graph's own value as the seed describes, clamped to its range; the same
/// `seed` gives the same variation. (Random seeds have no meaningful statistics: see offset_seeds.)
MATGRAPH_API Graph augment(const Graph& g, const ParamStatistics& stats, const AugmentOptions& opts, std::uint64_t seed,
                           const Registry& reg = Registry::global());

/// The graph with every node's `randomseed` moved by `offset` (wrapping inside its range): what a
/// new graph seed gives, kept in the nodes so that graphs of one structure still batch together.
MATGRAPH_API Graph offset_seeds(const Graph& g, std::int64_t offset, const Registry& reg = Registry::global());

// ---------------------------------------------------------------------------------------------
// Captions
// ---------------------------------------------------------------------------------------------

/// Words for a colour ("dark red", "light grey", ...), from a mean sRGB colour in [0, 1].
MATGRAPH_API std::string colour_words(double r, double g, double b);

/// A caption from the base graph's name, category and tags, colour words from the albedo and
/// surface words (rough, glossy, metallic, bumpy, smooth) from the maps (batch item `index`):
/// "weathered red brick wall, bricks; dark red and grey; rough, bumpy; running bond, mortar".
MATGRAPH_API std::string caption(const BaseGraph& base, const Maps& maps, std::int64_t index = 0);

/// Up to `count` captions of one sample (batch item `index` of `maps`, whose graph is
/// `variation`), drawn deterministically from `seed` out of the vocabulary of docs/dataset.md
/// ("Captions"): the first is caption(); the others combine a synonym of the category ("masonry"
/// for bricks), colour words, finish words (glossy, rough, metallic, worn, ...), structure words
/// read from the graph's node types and the base graph's tags (tiles, planks, weave, cracks,
/// scratches, spots, veins, grain, ...) and a scale word from the albedo's spectrum.
MATGRAPH_API std::vector<std::string> captions(const BaseGraph& base, const Graph& variation, const Maps& maps,
                                               std::int64_t index, std::uint64_t seed, int count = 5);
/// The caption words for a category ("bricks": "brick wall", "bricks", "masonry", ...); "other"'s
/// for an unknown one.
MATGRAPH_API const std::vector<std::string>& caption_category_words(const std::string& category);
/// Structure words of a graph's node types ("brick_generator": "bricks", "cells_2": "cells", ...).
MATGRAPH_API std::vector<std::string> graph_structure_words(const Graph& g);

// ---------------------------------------------------------------------------------------------
// Building, merging, reading
// ---------------------------------------------------------------------------------------------

/// The current dataset format version (manifest.json "version").
constexpr int kDatasetFormatVersion = 1;

/// Progress of a build: work units are base graphs.
struct DatasetProgress {
  std::int64_t units_done = 0, units_total = 0;
  std::int64_t samples = 0;  ///< kept so far
  std::int64_t variations_done = 0, variations_total = 0;
  double elapsed_s = 0.0;
};

/// Settings of build_dataset.
struct DatasetOptions {
  std::vector<std::string> sources;      ///< folders or files of .sbs / .json graphs
  std::string out;                       ///< the dataset folder (created; resumed if it holds the same build)
  int variations = 100;                  ///< parameter sets per split graph (the first is the graph's own)
  int resolution = 256;                  ///< evaluation and render resolution
  int image_resolution = 64;             ///< stored render size
  int jobs = 1;                          ///< worker threads (each with one intra-op thread when > 1)
  int shard_index = 0, shard_count = 1;  ///< build only the units i, i + N, i + 2N, ...
  std::uint64_t seed = 0;
  double val_fraction = 0.1;      ///< share of topologies held out for validation
  double dedup_threshold = 0.01;  ///< mean squared map difference below which a sample is a duplicate
  int batch = 8;                  ///< variations evaluated together
  /// Give each batch of variations (all but the graph's own) a fresh random-seed offset
  /// (offset_seeds): new noise realisations while the batch still evaluates as one.
  bool vary_seeds = true;
  bool lenient_sbs = true;
  std::string encoder = "texture";
  /// Weights of an encoder that needs them ("learned", "texture+learned"); empty: the embedded
  /// ones. Their hash is recorded in the manifest (a resumed build must use the same).
  std::string encoder_weights;
  SplitOptions split;
  GraphLimits limits;
  AugmentOptions augment;
  /// Called after every batch; returning false stops the build after the units in progress (the
  /// folder stays resumable).
  std::function<bool(const DatasetProgress&)> progress;
};

/// How many graphs or samples each step kept, and the build's outcome.
struct DatasetCounts {
  std::map<std::string, std::int64_t> steps;  ///< in pipeline order, see docs/dataset.md
  std::vector<std::string> step_order;        ///< the keys of `steps` in pipeline order
  std::int64_t samples = 0, train = 0, val = 0;
  std::int64_t units_done = 0, units_total = 0;
  bool complete = false;   ///< every unit of the shard is built
  bool cancelled = false;  ///< the progress callback stopped it
  double seconds = 0.0;
  std::vector<SourceProblem> problems;
};

/// Builds (or resumes) a dataset shard into opts.out. Deterministic: the same sources, settings and
/// seed give identical files whatever the number of jobs or interruptions. IoError / ValidationError
/// for unusable settings; a folder holding a different build is refused (Error naming the setting).
MATGRAPH_API DatasetCounts build_dataset(const DatasetOptions& opts);

/// Merges shard folders of one build (same settings, disjoint shards) into `out`: copies their
/// parts and writes one manifest. Error if settings differ, a unit is missing or built twice.
MATGRAPH_API DatasetCounts merge_datasets(const std::vector<std::string>& shards, const std::string& out);

/// One stored sample.
struct DatasetSample {
  std::string id;                                             ///< "<base_id>/<variation>"
  std::string base_id, topology_id, split, caption, variant;  ///< variant: the switch choices
  std::vector<std::string> captions;                          ///< every caption (the first is `caption`)
  int variation = 0;
  Graph graph;
  at::Tensor condition;  ///< dim, float32
  at::Tensor image;      ///< 3 x S x S float in [0, 1] (the render)
};

/// A dataset folder opened for reading. Samples are numbered 0..size()-1 within the chosen split
/// ("train", "val" or "all"), in unit order. Parts are read lazily and cached.
class MATGRAPH_API Dataset {
 public:
  /// ParseError / IoError for a missing or malformed manifest; Error for an unknown split.
  explicit Dataset(const std::string& dir, const std::string& split = "train");
  ~Dataset();
  Dataset(Dataset&&) noexcept;
  Dataset& operator=(Dataset&&) noexcept;
  std::int64_t size() const;
  /// Sample `i` (IndexError-like Error when out of range).
  DatasetSample at(std::int64_t i) const;
  /// The manifest as JSON text.
  const std::string& manifest_json() const;
  /// Every condition vector of the split, N x dim, and the matching base ids.
  at::Tensor conditions() const;
  std::vector<std::string> base_ids() const;
  /// Every stored render of the split, N x 3 x S x S uint8 (N x 3 x 0 x 0 when empty).
  at::Tensor images() const;
  /// The captions of every sample (datasets built before several captions were stored: one each).
  std::vector<std::vector<std::string>> captions() const;
  /// The topology id of every sample.
  std::vector<std::string> topology_ids() const;
  /// `encoder`'s vectors of every stored render of the split (N x dim float32), computed once and
  /// kept in DIR/embeddings/<encoder>-<weights hash>-<split>.safetensors (recomputed when that file
  /// is missing, unreadable or of another size; a read-only folder only loses the cache).
  at::Tensor embeddings(const Encoder& encoder) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace matgraph
