#pragma once
// matgraph condition encoders: images and text prompts to fixed-length vectors, the input the
// generative models are conditioned on and the space candidates are ranked and retrieved in; the
// learned image-text encoder's networks (trained by matgraph::train_encoder); and the retrieval
// measures used to judge them.
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "matgraph/core.hpp"
#include "matgraph/io.hpp"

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
  /// Whether the encoder reads text prompts (encode_text).
  virtual bool has_text() const { return false; }
  /// Embeddings of text prompts, B x dim() float32, in the space of encode()'s vectors.
  /// EvalError for a prompt with no usable content (prompt_words); ModelError when the encoder
  /// has no text tower.
  virtual at::Tensor encode_text(const std::vector<std::string>& texts) const;
  /// The prior: condition vectors of the encoder named `target` (e.g. "texture"), predicted from
  /// text prompts (B x that encoder's dim). ModelError when this encoder holds no prior for it.
  virtual at::Tensor prior(const std::vector<std::string>& texts, const std::string& target) const;
  /// The encoder whose condition vectors prior() predicts ("" when none).
  virtual std::string prior_target() const { return ""; }
  /// A hash of the weights (16 hex digits; "" for a weight-free encoder), recorded by models and
  /// datasets so that vectors from different weights are never mixed.
  virtual std::string weights_hash() const { return ""; }
};

/// Settings of make_encoder.
struct EncoderOptions {
  /// Weights file for encoders that need one: "learned" (empty: the weights embedded in the
  /// library), CLIP (later); unused by "texture".
  std::string weights;
};

/// The encoders by name:
///  - "texture" (the default, weight-free): a 300-number texture descriptor, invariant to
///    translation (circular) and made robust to lighting by normalising the luminance before the
///    texture statistics: Lab colour statistics and histograms, multi-scale oriented gradient
///    energies, radial and angular power-spectrum bands, and Gram matrices of a fixed random
///    three-layer convolutional network. Deterministic: the same image gives the same vector on
///    every machine.
///  - "learned": matgraph's own image-text encoder (LearnedEncoderNet), trained contrastively on
///    dataset renders and their captions (train_encoder); 256 numbers, unit length, compared by
///    cosine. Reads images and text; holds a prior into the "texture" space. Its default weights
///    are embedded in the library (docs/model-card.md).
///  - "texture+learned": both side by side (300 + 256 numbers), what the default model reads.
///    Text prompts give the prior's texture descriptor followed by the text embedding. Its
///    weights hash is the learned part's.
/// ModelError for an unknown name (the message lists the known ones), or for "learned" without
/// usable weights.
MATGRAPH_API std::unique_ptr<Encoder> make_encoder(const std::string& name = "texture",
                                                   const EncoderOptions& opts = {});
/// The names make_encoder accepts.
MATGRAPH_API const std::vector<std::string>& encoder_names();

/// The words of a text prompt as the learned encoder reads them: ASCII letters (lowercased)
/// and digits (other UTF-8 characters are kept inside words), split at everything else; at most
/// kMaxPromptWords words are used (a longer prompt is cut there) and at most kMaxPromptBytes bytes
/// are read. EvalError for bytes that are not UTF-8, and for a prompt with no word (empty, blank,
/// punctuation only), naming the problem.
MATGRAPH_API std::vector<std::string> prompt_words(const std::string& text);
constexpr std::size_t kMaxPromptWords = 64;
constexpr std::size_t kMaxPromptBytes = 100000;

/// Sizes of the learned encoder (recorded in its weights file).
struct LearnedEncoderConfig {
  std::int64_t image_size = 64;                           ///< side of the image tower's input
  std::vector<std::int64_t> widths = {32, 64, 128, 192};  ///< channels of its four stages
  std::int64_t text_buckets = 4096;                       ///< hashed word and character-trigram embeddings
  std::int64_t text_width = 128;
  std::int64_t dim = 256;    ///< the joint embedding
  std::string prior_target;  ///< encoder whose vectors the prior predicts ("" for none)
  std::int64_t prior_dim = 0, prior_hidden = 512;
};

/// The learned encoder's networks, on ATen: an image tower (four stages of strided and residual
/// 3 x 3 convolutions with group norm, mean and spread pooling, a projection), a text tower
/// (hashed words and character trigrams, a bag, a two-layer MLP), the prior (text embedding to a
/// standardised condition vector of `prior_target`), and a learned logit scale. Used for
/// inference by make_encoder("learned") and for training by train_encoder.
class MATGRAPH_API LearnedEncoderNet {
 public:
  /// A new, randomly initialised network (seeded, machine-independent).
  LearnedEncoderNet(const LearnedEncoderConfig& config, std::uint64_t seed);
  /// From a weights file's contents (write_safetensors(path, state(), metadata())); ParseError
  /// naming `where` for missing or misshapen tensors or metadata.
  static LearnedEncoderNet from_safetensors(const SafeTensors& st, const std::string& where);
  ~LearnedEncoderNet();
  LearnedEncoderNet(LearnedEncoderNet&&) noexcept;
  LearnedEncoderNet& operator=(LearnedEncoderNet&&) noexcept;
  const LearnedEncoderConfig& config() const;
  /// The learnable tensors by name (leaf tensors: set requires_grad to train them).
  std::map<std::string, at::Tensor>& parameters();
  const std::map<std::string, at::Tensor>& parameters() const;
  /// Every tensor to save, including the prior's target statistics.
  std::map<std::string, at::Tensor> state() const;
  std::map<std::string, std::string> metadata() const;
  /// Images (B x 3|4 x H x W sRGB in [0, 1], H, W >= 16) to the tower's input: the centred square,
  /// area-resized to image_size. EvalError on a wrong shape.
  at::Tensor prepare(const at::Tensor& images) const;
  /// Unit-length embeddings of prepared images (B x dim).
  at::Tensor embed_images(const at::Tensor& prepared) const;
  /// Unit-length embeddings of texts (B x dim); EvalError as prompt_words.
  at::Tensor embed_texts(const std::vector<std::string>& texts) const;
  /// The prior's standardised prediction from text embeddings (B x prior_dim), and the same in
  /// the target's own units (times the target's std, plus its mean).
  at::Tensor prior_standardised(const at::Tensor& text_embeddings) const;
  at::Tensor prior(const at::Tensor& text_embeddings) const;
  /// Sets the target statistics the prior is standardised by (prior_dim each).
  void set_prior_statistics(const at::Tensor& mean, const at::Tensor& std);
  /// exp of the learned logit scale of the contrastive losses.
  at::Tensor logit_scale() const;
  /// A hash of state() (16 hex digits).
  std::string weights_hash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Cosine similarities between the rows of `queries` (Q x D) and of `keys` (K x D): Q x K.
MATGRAPH_API at::Tensor cosine_similarities(const at::Tensor& queries, const at::Tensor& keys);

/// Squared Euclidean distances between the rows of `queries` (Q x D) and of `keys` (K x D): Q x K.
MATGRAPH_API at::Tensor descriptor_distances(const at::Tensor& queries, const at::Tensor& keys);

/// Leave-one-out retrieval: for every row of `descriptors` (N x D), its nearest other rows; the
/// share of rows whose k nearest include one with the same label, for each k of `ks` (recall@k).
/// Rows are compared in chunks, so N may be large. EvalError if the sizes disagree or N < 2.
MATGRAPH_API std::vector<double> retrieval_recall(const at::Tensor& descriptors,
                                                  const std::vector<std::int64_t>& labels,
                                                  const std::vector<int>& ks = {1, 5});

}  // namespace matgraph
