// make_encoder("texture+learned"): the texture descriptor and the learned embedding side by side
// in one condition vector, so that a model reads both how a prompt looks and what it shows.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include "encode/internal.hpp"

namespace matgraph::encode_detail {
namespace {

class JoinedEncoder final : public Encoder {
 public:
  JoinedEncoder(std::unique_ptr<Encoder> texture, std::unique_ptr<Encoder> learned)
      : texture_(std::move(texture)), learned_(std::move(learned)) {}
  std::string name() const override { return "texture+learned"; }
  std::int64_t dim() const override { return texture_->dim() + learned_->dim(); }
  at::Tensor encode(const at::Tensor& images) const override {
    return at::cat({texture_->encode(images), learned_->encode(images)}, 1).contiguous();
  }
  bool has_text() const override { return learned_->prior_target() == texture_->name(); }
  /// A text prompt's vector: the learned prior's prediction of the texture descriptor, then the
  /// text's own embedding in the place of the image embedding (the two towers share one space).
  at::Tensor encode_text(const std::vector<std::string>& texts) const override {
    if (!has_text())
      throw ModelError(fmt::format("encoder '{}': the learned weights hold no prior into '{}', so text has no {} part",
                                   name(), texture_->name(), texture_->name()));
    return at::cat({learned_->prior(texts, texture_->name()), learned_->encode_text(texts)}, 1).contiguous();
  }
  at::Tensor prior(const std::vector<std::string>& texts, const std::string& target) const override {
    return learned_->prior(texts, target);
  }
  std::string prior_target() const override { return learned_->prior_target(); }
  std::string weights_hash() const override { return learned_->weights_hash(); }

 private:
  std::unique_ptr<Encoder> texture_, learned_;
};

}  // namespace

std::unique_ptr<Encoder> make_joined_encoder(const std::string& weights) {
  return std::make_unique<JoinedEncoder>(make_texture_descriptor(), make_learned_encoder(weights));
}

}  // namespace matgraph::encode_detail
