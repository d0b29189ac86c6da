#pragma once
// Internal to the sampling area: nucleus sampling over a validity mask, and the three stages.
#include <bitset>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "matgraph/sampling.hpp"

namespace matgraph::sampling_detail {

/// Samples one index from `logits` (n floats) among those with allowed[i] != 0: temperature,
/// softmax over the allowed ones, keep the most likely up to probability top_p (at least one),
/// draw. Returns -1 when nothing is allowed.
int nucleus(const float* logits, const std::vector<char>& allowed, double top_p, double temperature,
            std::mt19937_64& rng);

/// Classifier-free guidance: lu + w (lc - lu), -inf where either is not finite; lc when lu is
/// undefined (no guidance). Contiguous.
at::Tensor guided(const at::Tensor& lc, const at::Tensor& lu, double w);

/// Lockstep decoding over a batch whose samples finish at different steps: alive[j] is the sample
/// in row j of the decoding states. Once an eighth of the rows are finished (done(sample)), their
/// rows leave `st` (and `su`, when given), so the batch shrinks instead of running to its longest
/// sample. Returns false when every sample is finished.
bool drop_finished_rows(std::vector<std::size_t>& alive, const std::function<bool(std::size_t)>& done, DecodeState& st,
                        DecodeState* su);

/// The state of one sample across the stages.
struct Draft {
  std::mt19937_64 rng;
  const GraphPrefix* prefix = nullptr;
  bool failed = false;
  std::string error;
  NodeSequence nodes;  // start ... stop
  std::vector<SlotEntry> slots;
  std::vector<int> edges;       // start ... stop
  std::vector<char> must_gray;  // per node (node-sequence index - 1): a colour switch forced off
  // After pruning: the final structure and parameters.
  GraphSequences final_seq;
  std::vector<char> final_must_gray;  // per final node
  int removed = 0;
  std::vector<int> param_tokens;
  void fail(std::string why) {
    if (!failed) {
      failed = true;
      error = std::move(why);
    }
  }
};

using Batch = std::vector<Draft*>;

void sample_nodes(const Model& m, const at::Tensor& cond, Batch& b, const SampleOptions& o);
void sample_edges(const Model& m, const at::Tensor& cond, Batch& b, const SampleOptions& o);
/// Removes nodes that reach no output and re-linearises (fills final_seq, final_must_gray).
void prune(const Model& m, Draft& d);
void sample_params(const Model& m, const at::Tensor& cond, Batch& b, const SampleOptions& o);

}  // namespace matgraph::sampling_detail
