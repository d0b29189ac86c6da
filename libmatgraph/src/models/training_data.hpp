#pragma once
// Internal to the models area: a dataset split as sequences in memory, and padded batches of it.
#include <cstdint>
#include <string>
#include <vector>

#include "matgraph/dataset.hpp"
#include "matgraph/models.hpp"

namespace matgraph::models_detail {

/// The node and edge sequences of one graph structure (shared by all its parameter variations).
struct Structure {
  NodeSequence nodes;
  std::vector<SlotEntry> slots;
  std::vector<int> edges;
};

/// One sample: its structure, its condition row and its parameter sequence with the auxiliary
/// values the model reads (key row, vector index, array index, node + 1).
struct SequenceSample {
  int structure = 0;
  std::int64_t row = 0;
  std::vector<std::int16_t> tok, key, vec, arr, node;
};

struct SplitData {
  std::vector<Structure> structures;
  std::vector<SequenceSample> samples;
  at::Tensor conditions;     // rows of the split, N x dim
  std::int64_t skipped = 0;  // samples left out (types outside the vocabulary, too long)
};

/// Which samples of a split to read: all, or a seeded random subset of `max_samples`.
std::vector<std::int64_t> choose_samples(std::int64_t size, std::int64_t max_samples, std::uint64_t seed);

/// Linearises the chosen samples of a split with the model's vocabulary (two threads).
SplitData prepare_split(const Dataset& ds, const std::vector<std::int64_t>& which, const Model& model);

/// A padded batch for one part: inputs and targets (-100 where nothing is predicted).
struct Batch {
  at::Tensor a, b, c, d, e;  // part-specific inputs (see make_batch)
  at::Tensor condition, use_null;
  at::Tensor targets, targets2;
  std::int64_t count = 0;  // predicted tokens
};

/// Builds the batch of samples `idx`; `dropout` the share given the "no condition" vector;
/// `blocks` parts of the condition replaced by `fill` (the training mean) in their share of the
/// other samples.
Batch make_batch(ModelPart part, const SplitData& data, const std::vector<std::int64_t>& idx, const Vocabulary& vocab,
                 double dropout, std::uint64_t seed, const std::vector<ConditionBlockDropout>& blocks = {},
                 const at::Tensor& fill = {});

/// Mean cross-entropy of a batch (the sum of the type and depth terms for nodes) and the
/// predicted-token count it averages over.
at::Tensor batch_loss(ModelPart part, const Model& model, const Batch& b);

/// Sample length used to group batches (node, pointer or parameter tokens).
std::int64_t sample_length(ModelPart part, const SplitData& data, std::int64_t i);

}  // namespace matgraph::models_detail
