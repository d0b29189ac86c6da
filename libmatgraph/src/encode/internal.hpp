#pragma once
// Internal to the encode area: the encoders' factories.
#include <memory>

#include "matgraph/encode.hpp"

namespace matgraph::encode_detail {
std::unique_ptr<Encoder> make_texture_descriptor();
}  // namespace matgraph::encode_detail
