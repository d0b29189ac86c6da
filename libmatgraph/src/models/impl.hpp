#pragma once
// Internal to the models area: what a Model holds.
#include <array>

#include "matgraph/models.hpp"
#include "models/networks.hpp"

namespace matgraph {

struct Model::Impl {
  ModelConfig config;
  Vocabulary vocab;
  std::string encoder;
  std::string encoder_hash;  // the encoder's weights hash ("" for weight-free encoders)
  std::int64_t dim = 0;
  at::Tensor cond_mean, cond_std;  // dim
  std::array<bool, 3> trained{};
  std::string training_info = "{}";
  /// The graph format whose parameter meanings the parameter tokens follow (config.json
  /// "graph_format"; 1 for models saved before version 2 existed).
  int graph_format = kGraphFormatVersion;
  std::vector<std::string> key_names;          // embedding row r + 1 is key_names[r] ("type/param")
  std::vector<std::vector<int>> keys_by_type;  // [type id][param id] -> row
  models_detail::Tables tables;
  std::unique_ptr<models_detail::NodeNet> nodes;
  std::unique_ptr<models_detail::EdgeNet> edges;
  std::unique_ptr<models_detail::ParamNet> params;

  /// Builds the networks from config, vocab and tables (tables and key_names already set).
  void build(std::uint64_t seed);
  /// Row lookups by name from key_names for the current registry.
  void index_keys();
  at::Tensor normalise(const at::Tensor& cond) const;
  models_detail::Store& store(ModelPart p) const;
};

namespace models_detail {
/// Tables and parameter keys of a new model for a vocabulary.
Tables tables_for(const ModelConfig& c, const Vocabulary& v, std::vector<std::string>& key_names);
}  // namespace models_detail

}  // namespace matgraph
