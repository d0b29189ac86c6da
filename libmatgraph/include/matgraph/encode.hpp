#pragma once
// matgraph condition encoders: images (later text) to fixed-length condition vectors, the input the
// generative models are conditioned on, and the retrieval measures used to judge them.
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "matgraph/core.hpp"

namespace matgraph {

/// Maps images to condition vectors. Implementations are immutable after construction, so one
/// encoder may be used from several threads at once.
class MATGRAPH_API Encoder {
 public:
  virtual ~Encoder();
  /// The name it is made by (make_encoder) and recorded under in datasets and model files.
  virtual std::string name() const = 0;
  /// The length of every condition vector.
  virtual std::int64_t dim() const = 0;
  /// Condition vectors of images: B x 3 (or 4, alpha ignored) x H x W, or one C x H x W image,
  /// sRGB-encoded in [0, 1], any square or non-square size of at least 16 px. Returns B x dim()
  /// float32. EvalError on a wrong shape.
  virtual at::Tensor encode(const at::Tensor& images) const = 0;
};

/// Settings of make_encoder.
struct EncoderOptions {
  /// Weights file for encoders that need one (CLIP, later); unused by "texture".
  std::string weights;
};

/// The encoders by name:
///  - "texture" (the default, weight-free): a 300-number texture descriptor, invariant to
///    translation (circular) and made robust to lighting by normalising the luminance before the
///    texture statistics: Lab colour statistics and histograms, multi-scale oriented gradient
///    energies, radial and angular power-spectrum bands, and Gram matrices of a fixed random
///    three-layer convolutional network. Deterministic: the same image gives the same vector on
///    every machine.
/// ModelError for an unknown name (the message lists the known ones).
MATGRAPH_API std::unique_ptr<Encoder> make_encoder(const std::string& name = "texture",
                                                   const EncoderOptions& opts = {});
/// The names make_encoder accepts.
MATGRAPH_API const std::vector<std::string>& encoder_names();

/// Squared Euclidean distances between the rows of `queries` (Q x D) and of `keys` (K x D): Q x K.
MATGRAPH_API at::Tensor descriptor_distances(const at::Tensor& queries, const at::Tensor& keys);

/// Leave-one-out retrieval: for every row of `descriptors` (N x D), its nearest other rows; the
/// share of rows whose k nearest include one with the same label, for each k of `ks` (recall@k).
/// Rows are compared in chunks, so N may be large. EvalError if the sizes disagree or N < 2.
MATGRAPH_API std::vector<double> retrieval_recall(const at::Tensor& descriptors,
                                                  const std::vector<std::int64_t>& labels,
                                                  const std::vector<int>& ks = {1, 5});

}  // namespace matgraph
