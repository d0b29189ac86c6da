#pragma once
// matgraph models: the three conditional transformers of the seed (nodes, edges as pointers into
// the slot list, parameters with a GCN over the graph), their model folder, and training.
// Modules are written on ATen directly (no torch/nn headers: they triple compile times); every
// learnable tensor has a stable name that is its key in the weights file.
#include <ATen/ATen.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "matgraph/core.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/sequence.hpp"

namespace matgraph {

/// The current version of a model folder (config.json "version").
constexpr int kModelFormatVersion = 1;

/// The three models, as named on the command line and in weight keys.
enum class ModelPart { Nodes = 0, Edges = 1, Params = 2 };
MATGRAPH_API const char* to_string(ModelPart p);
/// "nodes", "edges", "params"; Error otherwise.
MATGRAPH_API ModelPart model_part_from_string(const std::string& s);

/// Width, layers and attention heads of one transformer.
struct TransformerSize {
  int width = 40, layers = 2, heads = 4;
};

/// Sizes and limits of a model (saved in config.json). The defaults are the seed's.
struct ModelConfig {
  TransformerSize nodes{40, 2, 4};
  TransformerSize edges{48, 2, 4};
  TransformerSize params{96, 4, 4};
  int slot_encoder_layers = 2;  ///< non-causal layers over the slot list (edge model)
  int node_encoder_layers = 2;  ///< non-causal layers over S_n (parameter model)
  int gcn_layers = 6;           ///< residual GCN layers over the edges (parameter model)
  int max_nodes = 80, max_edges = 200, max_slots = 210;
  int max_depth = 80;
  int max_param_tokens = 1280;     ///< longer parameter sequences are left out of training
  double condition_dropout = 0.1;  ///< share of training samples given the "no condition" vector
};

/// A decoding session of one model over a batch: key/value caches and the per-sample values
/// computed once (condition vectors, slot embeddings, node embeddings). Made by Model::begin_*.
struct MATGRAPH_API DecodeState {
  ModelPart part = ModelPart::Nodes;
  std::int64_t batch = 0, step = 0, capacity = 0;
  std::vector<at::Tensor> keys, values;  ///< per layer: B x H x capacity x head width
  at::Tensor condition;                  ///< B x layers x width (already mapped)
  at::Tensor memory;                     ///< edges: slot embeddings B x S x W; params: node embeddings B x N x W
  at::Tensor memory_mask;                ///< edges: B x S, true for real slots
};

/// Keeps only the batch rows `rows` of a decoding session, in that order (a sampler stops decoding
/// the samples that are finished); step and capacity stay. ModelError on a row outside the batch.
MATGRAPH_API void keep_rows(DecodeState& s, const std::vector<std::int64_t>& rows);

/// The inputs of one incremental decoding step for a batch (one entry per sample); the position
/// is the state's step. "next_*" are the auxiliary values of the token about to be predicted,
/// which the sampler always knows (they follow from the node types).
struct NodeStepInput {
  std::vector<int> type, depth;  ///< the token just emitted (start at step 0)
};
struct EdgeStepInput {
  std::vector<int> slot;  ///< the slot-list index just emitted (0 = start)
};
struct ParamStepInput {
  std::vector<int> token;                                         ///< the token just emitted
  std::vector<int> next_key, next_vector, next_array, next_node;  ///< next_node: node index + 1 (0: none)
};

/// Model inputs built from sequences (shared by training and sampling).
/// Slot features B x S x 5 (type, node + 1, depth, slot id, position) and mask B x S.
MATGRAPH_API std::pair<at::Tensor, at::Tensor> slot_tensors(const std::vector<std::vector<SlotEntry>>& slots);
/// Node features B x N x 3 (type, depth, position), mask B x N and adjacency B x N x N (1 where an
/// edge joins two nodes; indices are node-sequence positions, node k at k + 1) from node sequences,
/// their slot lists and pointer sequences (complete or partial: pairs are read while both ends exist).
struct GraphTensors {
  at::Tensor nodes, node_mask, adjacency;
};
MATGRAPH_API GraphTensors graph_tensors(const std::vector<const NodeSequence*>& nodes,
                                        const std::vector<const std::vector<SlotEntry>*>& slots,
                                        const std::vector<const std::vector<int>*>& edges);

/// A model folder in memory: configuration, vocabulary, condition statistics and the weights of
/// whichever parts have been trained. Immutable after loading, so one Model may serve several
/// threads that each hold their own DecodeState.
class MATGRAPH_API Model {
 public:
  /// A new, randomly initialised model (seeded) for a vocabulary and an encoder. Condition
  /// statistics start at mean 0, deviation 1.
  Model(const Vocabulary& vocab, const ModelConfig& config, const std::string& encoder, std::int64_t condition_dim,
        std::uint64_t seed = 0);
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  /// Loads a model folder (config.json + weights.safetensors). ModelError naming the file and
  /// the problem: missing files, another format, a newer version, a missing or misshapen tensor.
  static Model load(const std::string& dir);
  /// The default model embedded in the library (trained on the corpus and the base graphs).
  static const Model& default_model();
  /// Writes config.json and weights.safetensors into `dir` (created), atomically per file.
  void save(const std::string& dir) const;

  const ModelConfig& config() const;
  const Vocabulary& vocabulary() const;
  const std::string& encoder() const;
  std::int64_t condition_dim() const;
  /// The weights hash of the encoder whose vectors the model was trained on (Encoder::
  /// weights_hash; "" for a weight-free encoder or a model saved before hashes were recorded).
  const std::string& encoder_weights_hash() const;
  void set_encoder_weights_hash(const std::string& hash);
  /// ModelError unless `encoder` gives the vectors this model reads: the same name, length and
  /// weights hash (`what` begins the message, e.g. "generate").
  void check_encoder(const Encoder& encoder, const std::string& what) const;
  /// A copy that reads a longer condition (`encoder`, `dim`, `hash`) whose first
  /// condition_dim() numbers are this model's: the new inputs start with zero weights, so the
  /// copy samples exactly as this model does until it is trained further (fine-tuning onto a
  /// joined encoder, e.g. "texture" -> "texture+learned"). ModelError when `encoder` does not
  /// begin with this model's encoder ("a+b" begins with "a") or `dim` is not larger.
  Model with_condition(const std::string& encoder, std::int64_t dim, const std::string& hash) const;
  /// Whether a part has trained weights (a folder may hold only some parts).
  bool trained(ModelPart p) const;
  void set_trained(ModelPart p, bool t);
  /// Free-form JSON object about how it was trained (data, command, losses, time).
  const std::string& training_info() const;
  /// The graph format version whose parameter meanings the model's parameter tokens follow: the
  /// version of the graphs it was trained on (1 for models saved before version 2). Sampling
  /// upgrades what an older model emits to the current version (upgrade_graph).
  int graph_format() const;
  void set_training_info(const std::string& json_object);
  /// Condition statistics: vectors are normalised by (c - mean) / std before the MLP.
  void set_condition_statistics(const at::Tensor& mean, const at::Tensor& std);
  /// The condition statistics (mean, std), copies.
  std::pair<at::Tensor, at::Tensor> condition_statistics() const;

  /// Every learnable tensor of a part by name ("nodes.layer0.attn.qkv.weight", ...); the tensors
  /// are the model's own (training updates them in place).
  std::map<std::string, at::Tensor> parameters(ModelPart p) const;
  std::int64_t num_parameters(ModelPart p) const;

  // --- teacher-forced forward passes (training); sequences padded on the right -----------------
  /// Node model: types/depths/positions B x T (int64), condition B x dim (rows of `use_null` true
  /// get the "no condition" vector). Returns (type logits B x (T-1) x V, depth logits
  /// B x (T-1) x D) predicting positions 1..T-1.
  std::pair<at::Tensor, at::Tensor> forward_nodes(const at::Tensor& types, const at::Tensor& depths,
                                                  const at::Tensor& positions, const at::Tensor& condition,
                                                  const at::Tensor& use_null) const;
  /// Edge model: slot features B x S x 5 (type, node+1, depth, slot id, position; padded rows
  /// have mask false), slot mask B x S, pointer sequence B x T (slot indices). Returns pointer
  /// logits B x (T-1) x S for positions 1..T-1 (padded slots at -inf).
  at::Tensor forward_edges(const at::Tensor& slots, const at::Tensor& slot_mask, const at::Tensor& pointers,
                           const at::Tensor& condition, const at::Tensor& use_null) const;
  /// Parameter model: node sequence B x N x 3 (type, depth, position) with mask B x N, the
  /// adjacency B x N x N (symmetric, 0/1, no self loops), parameter sequence B x T x 6 (token,
  /// position, key, vector, array, node+1). Returns logits B x (T-1) x V for positions 1..T-1.
  at::Tensor forward_params(const at::Tensor& nodes, const at::Tensor& node_mask, const at::Tensor& adjacency,
                            const at::Tensor& params, const at::Tensor& condition, const at::Tensor& use_null) const;

  // --- incremental decoding (sampling); exact: same logits as the forward passes ---------------
  /// `condition` B x dim, or undefined for unconditional decoding of `batch` samples.
  DecodeState begin_nodes(const at::Tensor& condition, std::int64_t batch, std::int64_t capacity) const;
  /// Returns the decoder state B x W after feeding one token per sample.
  at::Tensor step_nodes(DecodeState& s, const NodeStepInput& in) const;
  /// Depth logits B x D and, given the chosen next depths, type logits B x V from a state.
  at::Tensor node_depth_logits(const at::Tensor& state) const;
  at::Tensor node_type_logits(const at::Tensor& state, const std::vector<int>& next_depth) const;

  DecodeState begin_edges(const at::Tensor& condition, std::int64_t batch, const at::Tensor& slots,
                          const at::Tensor& slot_mask, std::int64_t capacity) const;
  /// Pointer logits B x S (padded slots at -inf).
  at::Tensor step_edges(DecodeState& s, const EdgeStepInput& in) const;

  DecodeState begin_params(const at::Tensor& condition, std::int64_t batch, const at::Tensor& nodes,
                           const at::Tensor& node_mask, const at::Tensor& adjacency, std::int64_t capacity) const;
  /// Token logits B x V.
  at::Tensor step_params(DecodeState& s, const ParamStepInput& in) const;

  /// The embedding row of parameter `param_id` (index in the name-sorted list, as in
  /// ParamSequence::param_ids) of vocabulary type `type_id`; 0 for specials and unknown keys.
  int param_key(int type_id, int param_id) const;
  /// Slot-id table size (max outputs + max inputs of any vocabulary type).
  int slot_ids() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  explicit Model(std::unique_ptr<Impl> impl);
};

/// Where a training run stands; passed to TrainOptions::progress after every step.
struct TrainProgress {
  ModelPart part = ModelPart::Nodes;
  int epoch = 0, epochs = 0;
  std::int64_t step = 0, steps = 0;  ///< within this part's run
  double loss = 0.0;                 ///< running mean of the training loss
  double val_loss = -1.0;            ///< last validation loss (-1 before the first)
  double best_val_loss = -1.0;
  double elapsed_s = 0.0, eta_s = 0.0;
};

/// During training, a block of the condition vector (numbers [begin, end)) replaced by its
/// training mean in a share `p` of the samples: the model learns to read each part of a joined
/// condition on its own (e.g. the learned embedding, [300, 556) of "texture+learned", where the
/// descriptor alone already tells the training graphs apart). Sampling is unchanged.
struct ConditionBlockDropout {
  std::int64_t begin = 0, end = 0;
  double p = 0.0;
};

/// Settings of train().
struct TrainOptions {
  std::string data;  ///< dataset folder (matgraph dataset build)
  std::string out;   ///< model folder to write
  std::vector<ModelPart> parts = {ModelPart::Nodes, ModelPart::Edges, ModelPart::Params};
  int epochs = 4;
  int batch = 64;
  double lr = 1e-3;  ///< AdamW peak learning rate (warm-up, then cosine decay to 10 %)
  double weight_decay = 0.01;
  double clip = 1.0;  ///< gradient norm clip
  /// Learning-rate multiplier of the condition MLPs ("*.cond.*" tensors), so that fine-tuning can
  /// strengthen how much a part reads the prompt without disturbing the rest.
  double condition_lr_scale = 1.0;
  /// Blocks of the condition dropped independently in training samples (ConditionBlockDropout).
  std::vector<ConditionBlockDropout> condition_block_dropout;
  /// Epochs per part where set (e.g. cheap node and edge models trained longer).
  std::map<ModelPart, int> part_epochs;
  /// Validation this many times per epoch (at least once, at its end).
  int validations_per_epoch = 2;
  /// Which weights each validation keeps: true, those with the lowest validation loss so far
  /// (validation is on unseen topologies); false, the latest (for fine-tuning runs judged by
  /// sampling quality rather than by that loss). The log records both losses either way.
  bool keep_best = true;
  bool resume = false;           ///< continue the run saved in out/train_state
  std::int64_t max_samples = 0;  ///< use at most this many training samples (0: all)
  /// Where `out` holds no model yet: start from the model in this folder (its vocabulary, sizes,
  /// weights and condition statistics) instead of a new one. A model reading a shorter condition
  /// that the dataset's begins with ("texture" for a "texture+learned" dataset) is widened first
  /// (Model::with_condition). Empty: a new model.
  std::string init;
  /// Stop each part after this many optimiser steps (0: run every epoch), validating and saving
  /// there; the learning-rate schedule still spans all epochs, so a capped run is the start of
  /// the full one (a time budget).
  std::int64_t max_steps = 0;
  std::uint64_t seed = 0;
  int threads = 0;  ///< intra-op threads for this call, restored after (0: keep the caller's set_num_threads setting)
  ModelConfig config;   ///< sizes of a new model (ignored when `out` already holds one)
  std::string command;  ///< recorded in config.json (how it was trained)
  /// Data-parallel hook: called with every gradient after backward, before clipping; an
  /// implementation averages them across processes in place. Unset: one process.
  std::function<void(std::vector<at::Tensor>& grads)> all_reduce;
  /// Called after every step; returning false stops training (the state saved so far resumes).
  std::function<bool(const TrainProgress&)> progress;
};

/// What a training run produced.
struct TrainReport {
  struct Part {
    ModelPart part = ModelPart::Nodes;
    int epochs = 0;
    std::int64_t steps = 0, train_sequences = 0, val_sequences = 0, skipped = 0;
    double best_val_loss = -1.0, final_train_loss = -1.0, seconds = 0.0;
  };
  std::vector<Part> parts;
  std::string log_csv, loss_png;  ///< paths written in `out`
  double seconds = 0.0;
  bool cancelled = false;
};

/// Trains the chosen parts on a dataset with teacher forcing and cross-entropy, keeping the
/// weights with the lowest validation loss in `out` (config.json + weights.safetensors), a CSV log
/// (train_log.csv) and a loss-curve picture (loss.png). A new folder gets a vocabulary fitted on
/// the training graphs; an existing one keeps its vocabulary and the parts not trained. Error for
/// a missing or empty dataset, a dataset encoded with another encoder than the model's, or
/// `resume` without a saved state.
MATGRAPH_API TrainReport train(const TrainOptions& opts);

// ---------------------------------------------------------------------------------------------
// The learned image-text encoder
// ---------------------------------------------------------------------------------------------

struct EncoderTrainProgress {
  std::int64_t step = 0, steps = 0;
  double loss = 0.0, seconds = 0.0;
};

/// Settings of train_encoder.
struct EncoderTrainOptions {
  std::string data;  ///< dataset folder (its renders, captions and condition vectors)
  std::string out;   ///< folder for weights.safetensors, train_log.csv, loss.png, train_state.safetensors
  int steps = 1500;
  int batch = 128;   ///< images per step: batch / 2 base graphs, two samples of each
  double lr = 2e-3;  ///< AdamW peak (warm-up over 5 %, cosine decay to 10 %)
  double weight_decay = 0.05;
  double clip = 1.0;
  double image_image_weight = 1.0;  ///< of the image-image term (two samples of one base graph)
  double prior_weight = 1.0;        ///< of the prior's regression of the condition vectors
  int validations = 10;             ///< validations (and saves) over the run
  bool resume = false;              ///< continue from out/train_state.safetensors (same settings)
  std::uint64_t seed = 0;
  int threads = 0;                                            ///< intra-op threads for this call (0: keep the caller's)
  LearnedEncoderConfig config;                                ///< sizes (the prior's target is the dataset's encoder)
  std::function<bool(const EncoderTrainProgress&)> progress;  ///< false stops (resumable)
};

struct EncoderTrainReport {
  std::int64_t steps = 0;
  double seconds = 0.0, final_train_loss = -1.0, final_val_loss = -1.0;
  double val_text_recall = -1.0;  ///< text -> image recall@1 by base graph on held-out renders
  std::string weights, log_csv, loss_png;
  bool cancelled = false;
};

/// Trains the learned encoder (make_encoder("learned", {weights})) on a dataset: symmetric
/// InfoNCE between augmented renders and one of their captions, InfoNCE between two samples of
/// the same base graph (the embedding follows structure, not only colour), and the prior
/// regressing the dataset's condition vectors from the text embedding. Augmentations move the
/// renders towards photographs: crops of 35-100 %, 90-degree rotations, flips, light intensity,
/// direction and vignetting, white balance, saturation, contrast, gamma, blur, resolution loss,
/// noise. Deterministic for a seed; resumable. Error for a missing dataset or one with fewer than
/// two base graphs, or `resume` without a saved state.
MATGRAPH_API EncoderTrainReport train_encoder(const EncoderTrainOptions& opts);

}  // namespace matgraph
