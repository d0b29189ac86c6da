#pragma once
// Internal to the encode area: the encoders' factories.
#include <memory>
#include <string>

#include "matgraph/encode.hpp"

namespace matgraph::encode_detail {
std::unique_ptr<Encoder> make_texture_descriptor();
/// "learned" from a weights file, or the embedded weights when `weights` is empty.
std::unique_ptr<Encoder> make_learned_encoder(const std::string& weights);
/// "texture+learned": both vectors side by side (the learned part from `weights` as above).
std::unique_ptr<Encoder> make_joined_encoder(const std::string& weights);
}  // namespace matgraph::encode_detail
