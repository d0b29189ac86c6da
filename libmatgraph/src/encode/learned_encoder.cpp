// make_encoder("learned"): the learned image-text encoder behind the Encoder interface, with its
// default weights embedded in the library.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include "encode/internal.hpp"

namespace matgraph {

// Base-class defaults for encoders without text.
at::Tensor Encoder::encode_text(const std::vector<std::string>&) const {
  throw ModelError(fmt::format("encoder '{}' reads no text prompts (use the 'learned' encoder)", name()));
}
at::Tensor Encoder::prior(const std::vector<std::string>&, const std::string& target) const {
  throw ModelError(fmt::format("encoder '{}' holds no prior into '{}'", name(), target));
}

namespace encode_detail {
namespace {

class LearnedEncoder final : public Encoder {
 public:
  /// One immutable network, shared by every encoder made from the same weights (the embedded
  /// ones are read and hashed once per process).
  LearnedEncoder(std::shared_ptr<const LearnedEncoderNet> net, std::string hash)
      : net_(std::move(net)), hash_(std::move(hash)) {}
  std::string name() const override { return "learned"; }
  std::int64_t dim() const override { return net_->config().dim; }
  at::Tensor encode(const at::Tensor& images) const override {
    at::NoGradGuard ng;
    at::Tensor x = images.dim() == 3 ? images.unsqueeze(0) : images;
    return net_->embed_images(net_->prepare(x)).contiguous();
  }
  bool has_text() const override { return true; }
  at::Tensor encode_text(const std::vector<std::string>& texts) const override {
    at::NoGradGuard ng;
    return net_->embed_texts(texts).contiguous();
  }
  at::Tensor prior(const std::vector<std::string>& texts, const std::string& target) const override {
    if (net_->config().prior_target.empty() || target != net_->config().prior_target)
      return Encoder::prior(texts, target);
    at::NoGradGuard ng;
    return net_->prior(net_->embed_texts(texts)).contiguous();
  }
  std::string prior_target() const override { return net_->config().prior_target; }
  std::string weights_hash() const override { return hash_; }

 private:
  std::shared_ptr<const LearnedEncoderNet> net_;
  std::string hash_;
};

}  // namespace

#ifdef MATGRAPH_DEFAULT_ENCODER_FILE
__asm__(
    ".section .rodata\n"
    ".balign 64\n"
    ".hidden mg_default_encoder_weights\n"
    "mg_default_encoder_weights:\n"
    ".incbin \"" MATGRAPH_DEFAULT_ENCODER_FILE
    "\"\n"
    ".hidden mg_default_encoder_weights_end\n"
    "mg_default_encoder_weights_end:\n"
    ".previous\n");
extern "C" const char mg_default_encoder_weights[], mg_default_encoder_weights_end[];
#endif

std::unique_ptr<Encoder> make_learned_encoder(const std::string& weights) {
  if (!weights.empty()) {
    auto net = std::make_shared<const LearnedEncoderNet>(
        LearnedEncoderNet::from_safetensors(read_safetensors(weights), weights));
    return std::make_unique<LearnedEncoder>(net, net->weights_hash());
  }
#ifdef MATGRAPH_DEFAULT_ENCODER_FILE
  static const std::pair<std::shared_ptr<const LearnedEncoderNet>, std::string> embedded = [] {
    const std::string where = "the embedded learned encoder";
    SafeTensors st =
        parse_safetensors(mg_default_encoder_weights,
                          static_cast<std::size_t>(mg_default_encoder_weights_end - mg_default_encoder_weights), where);
    auto net = std::make_shared<const LearnedEncoderNet>(LearnedEncoderNet::from_safetensors(st, where));
    return std::make_pair(net, net->weights_hash());
  }();
  return std::make_unique<LearnedEncoder>(embedded.first, embedded.second);
#else
  throw ModelError(
      "encoder 'learned': this matgraph was built without embedded encoder weights "
      "(libmatgraph/data/encoders/learned.safetensors was missing); pass a weights file");
#endif
}

}  // namespace encode_detail
}  // namespace matgraph
