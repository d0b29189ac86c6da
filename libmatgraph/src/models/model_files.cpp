// The model folder: config.json (sizes, vocabulary, parameter keys, condition statistics,
// training record) and weights.safetensors (every tensor of the three parts).
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "matgraph/io.hpp"
#include "models/impl.hpp"

namespace matgraph {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace models_detail;

namespace {

constexpr const char* kFormat = "matgraph.model";
constexpr ModelPart kParts[] = {ModelPart::Nodes, ModelPart::Edges, ModelPart::Params};

json size_json(const TransformerSize& s) { return {{"width", s.width}, {"layers", s.layers}, {"heads", s.heads}}; }
TransformerSize size_from(const json& j) {
  return {j.at("width").get<int>(), j.at("layers").get<int>(), j.at("heads").get<int>()};
}

std::vector<double> to_vec(const at::Tensor& t) {
  at::Tensor c = t.to(at::kDouble).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

std::string config_text(const Model::Impl& m) {
  json j;
  j["format"] = kFormat;
  j["version"] = kModelFormatVersion;
  j["encoder"] = {{"name", m.encoder}, {"dim", m.dim}};
  if (!m.encoder_hash.empty()) j["encoder"]["weights_hash"] = m.encoder_hash;
  j["graph_format"] = m.graph_format;
  const ModelConfig& c = m.config;
  j["config"] = {{"nodes", size_json(c.nodes)},
                 {"edges", size_json(c.edges)},
                 {"params", size_json(c.params)},
                 {"slot_encoder_layers", c.slot_encoder_layers},
                 {"node_encoder_layers", c.node_encoder_layers},
                 {"gcn_layers", c.gcn_layers},
                 {"max_nodes", c.max_nodes},
                 {"max_edges", c.max_edges},
                 {"max_slots", c.max_slots},
                 {"max_depth", c.max_depth},
                 {"max_param_tokens", c.max_param_tokens},
                 {"condition_dropout", c.condition_dropout}};
  const Tables& t = m.tables;
  j["tables"] = {{"node_vocab", t.node_vocab},
                 {"param_vocab", t.param_vocab},
                 {"depths", t.depths},
                 {"positions", t.positions},
                 {"slot_ids", t.slot_ids},
                 {"slot_positions", t.slot_positions},
                 {"edge_positions", t.edge_positions},
                 {"param_positions", t.param_positions},
                 {"vectors", t.vectors},
                 {"arrays", t.arrays}};
  for (ModelPart p : kParts) j["trained"][to_string(p)] = m.trained[static_cast<std::size_t>(p)];
  j["condition"] = {{"mean", to_vec(m.cond_mean)}, {"std", to_vec(m.cond_std)}};
  j["training"] = json::parse(m.training_info.empty() ? "{}" : m.training_info);
  j["vocabulary"] = json::parse(m.vocab.to_json());
  j["param_keys"] = m.key_names;
  return j.dump(1) + "\n";
}

/// Builds an Impl from config text (networks initialised, weights not yet read).
std::unique_ptr<Model::Impl> impl_from_config(const std::string& text, const std::string& where) {
  auto bad = [&](const std::string& why) { return ModelError(fmt::format("{}: {}", where, why)); };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw bad(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw bad("not a matgraph model configuration (format is not \"matgraph.model\")");
  auto impl = std::make_unique<Model::Impl>();
  try {
    const int version = j.at("version").get<int>();
    if (version > kModelFormatVersion)
      throw bad(fmt::format("model format version {} is newer than this matgraph reads ({}); upgrade matgraph", version,
                            kModelFormatVersion));
    impl->encoder = j.at("encoder").at("name").get<std::string>();
    impl->dim = j.at("encoder").at("dim").get<std::int64_t>();
    impl->encoder_hash = j.at("encoder").value("weights_hash", std::string());
    impl->graph_format = j.value("graph_format", 1);
    if (impl->graph_format < 1 || impl->graph_format > kGraphFormatVersion)
      throw ModelError(fmt::format("the model speaks graph format {}; this build reads 1 to {}", impl->graph_format,
                                   kGraphFormatVersion));
    const json& c = j.at("config");
    ModelConfig& mc = impl->config;
    mc.nodes = size_from(c.at("nodes"));
    mc.edges = size_from(c.at("edges"));
    mc.params = size_from(c.at("params"));
    mc.slot_encoder_layers = c.at("slot_encoder_layers").get<int>();
    mc.node_encoder_layers = c.at("node_encoder_layers").get<int>();
    mc.gcn_layers = c.at("gcn_layers").get<int>();
    mc.max_nodes = c.at("max_nodes").get<int>();
    mc.max_edges = c.at("max_edges").get<int>();
    mc.max_slots = c.at("max_slots").get<int>();
    mc.max_depth = c.at("max_depth").get<int>();
    mc.max_param_tokens = c.at("max_param_tokens").get<int>();
    mc.condition_dropout = c.at("condition_dropout").get<double>();
    for (const TransformerSize* s : {&mc.nodes, &mc.edges, &mc.params})
      if (s->width <= 0 || s->heads <= 0 || s->layers <= 0 || s->width % s->heads != 0 || s->width > 4096 ||
          s->layers > 64)
        throw bad(fmt::format("transformer size {}/{}/{} is not usable (width a multiple of heads)", s->width,
                              s->layers, s->heads));
    const json& t = j.at("tables");
    Tables& tb = impl->tables;
    tb.node_vocab = t.at("node_vocab").get<std::int64_t>();
    tb.param_vocab = t.at("param_vocab").get<std::int64_t>();
    tb.depths = t.at("depths").get<std::int64_t>();
    tb.positions = t.at("positions").get<std::int64_t>();
    tb.slot_ids = t.at("slot_ids").get<std::int64_t>();
    tb.slot_positions = t.at("slot_positions").get<std::int64_t>();
    tb.edge_positions = t.at("edge_positions").get<std::int64_t>();
    tb.param_positions = t.at("param_positions").get<std::int64_t>();
    tb.vectors = t.at("vectors").get<std::int64_t>();
    tb.arrays = t.at("arrays").get<std::int64_t>();
    impl->key_names = j.at("param_keys").get<std::vector<std::string>>();
    tb.param_keys = static_cast<std::int64_t>(impl->key_names.size()) + 1;
    for (ModelPart p : kParts) impl->trained[static_cast<std::size_t>(p)] = j.at("trained").value(to_string(p), false);
    const auto mean = j.at("condition").at("mean").get<std::vector<double>>();
    const auto sd = j.at("condition").at("std").get<std::vector<double>>();
    if (static_cast<std::int64_t>(mean.size()) != impl->dim || static_cast<std::int64_t>(sd.size()) != impl->dim)
      throw bad(
          fmt::format("condition statistics have {} / {} entries, the encoder {}", mean.size(), sd.size(), impl->dim));
    impl->cond_mean = at::tensor(mean, at::kDouble).to(at::kFloat);
    impl->cond_std = at::tensor(sd, at::kDouble).to(at::kFloat);
    impl->training_info = j.value("training", json::object()).dump();
    try {
      impl->vocab = Vocabulary::from_json(j.at("vocabulary").dump());
    } catch (const Error& e) {
      throw bad(std::string("vocabulary: ") + e.what());
    }
    if (impl->vocab.node_vocab() != tb.node_vocab || impl->vocab.param_vocab() != tb.param_vocab)
      throw bad("the vocabulary does not match the model's tables");
    for (const auto& name : impl->vocab.types())
      if (!Registry::global().find(name))
        throw bad(fmt::format("node type '{}' of the model is not in this matgraph's registry", name));
  } catch (const json::exception& e) {
    throw bad(std::string("malformed configuration: ") + e.what());
  }
  impl->build(0);
  return impl;
}

void read_weights(Model::Impl& impl, const SafeTensors& st, const std::string& where) {
  at::NoGradGuard ng;
  for (ModelPart p : kParts) {
    for (auto& [name, t] : impl.store(p).tensors()) {
      auto it = st.tensors.find(name);
      if (it == st.tensors.end()) {
        if (impl.trained[static_cast<std::size_t>(p)])
          throw ModelError(
              fmt::format("{}: tensor '{}' of the trained {} model is missing", where, name, to_string(p)));
        continue;
      }
      if (it->second.sizes() != t.sizes())
        throw ModelError(fmt::format("{}: tensor '{}' has shape {}, the model expects {}", where, name,
                                     fmt::join(it->second.sizes(), "x"), fmt::join(t.sizes(), "x")));
      if (!at::isfinite(it->second.to(at::kFloat)).all().item<bool>())
        throw ModelError(fmt::format("{}: tensor '{}' holds non-finite values", where, name));
      t.copy_(it->second.to(at::kFloat));
    }
  }
}

}  // namespace

Model Model::load(const std::string& dir) {
  const fs::path d(dir), cfg = d / "config.json", w = d / "weights.safetensors";
  if (!fs::is_directory(d)) throw ModelError(fmt::format("model folder '{}' does not exist", dir));
  if (!fs::exists(cfg)) throw ModelError(fmt::format("'{}' is not a model folder: it has no config.json", dir));
  if (!fs::exists(w)) throw ModelError(fmt::format("'{}' is not a model folder: it has no weights.safetensors", dir));
  std::string text;
  try {
    text = read_text(cfg.string());
  } catch (const Error& e) {
    throw ModelError(e.what());
  }
  auto impl = impl_from_config(text, cfg.string());
  SafeTensors st;
  try {
    st = read_safetensors(w.string());
  } catch (const Error& e) {
    throw ModelError(fmt::format("{} (the model's weights)", e.what()));
  }
  if (st.metadata.count("format") && st.metadata.at("format") != kFormat)
    throw ModelError(fmt::format("{}: not matgraph model weights (format '{}')", w.string(), st.metadata.at("format")));
  read_weights(*impl, st, w.string());
  return Model(std::move(impl));
}

void Model::save(const std::string& dir) const {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create model folder '{}': {}", dir, ec.message()));
  std::map<std::string, at::Tensor> all;
  for (ModelPart p : kParts)
    for (const auto& [name, t] : impl_->store(p).tensors()) all[name] = t.detach().contiguous();
  write_safetensors((fs::path(dir) / "weights.safetensors").string(), all, {{"format", kFormat}});
  write_text_atomic((fs::path(dir) / "config.json").string(), config_text(*impl_));
}

// --- the embedded default model --------------------------------------------------------------
#ifdef MATGRAPH_DEFAULT_MODEL_DIR
#define MG_STR2(x) #x
#define MG_STR(x) MG_STR2(x)
__asm__(
    ".section .rodata\n"
    ".balign 64\n"
    ".hidden mg_default_model_config\n"
    "mg_default_model_config:\n"
    ".incbin \"" MATGRAPH_DEFAULT_MODEL_DIR
    "/config.json\"\n"
    ".hidden mg_default_model_config_end\n"
    "mg_default_model_config_end:\n"
    ".balign 64\n"
    ".hidden mg_default_model_weights\n"
    "mg_default_model_weights:\n"
    ".incbin \"" MATGRAPH_DEFAULT_MODEL_DIR
    "/weights.safetensors\"\n"
    ".hidden mg_default_model_weights_end\n"
    "mg_default_model_weights_end:\n"
    ".previous\n");
extern "C" const char mg_default_model_config[], mg_default_model_config_end[];
extern "C" const char mg_default_model_weights[], mg_default_model_weights_end[];
#endif

const Model& Model::default_model() {
#ifdef MATGRAPH_DEFAULT_MODEL_DIR
  static const Model model = [] {
    const std::string where = "the embedded default model";
    auto impl = impl_from_config(std::string(mg_default_model_config, mg_default_model_config_end), where);
    SafeTensors st =
        parse_safetensors(mg_default_model_weights,
                          static_cast<std::size_t>(mg_default_model_weights_end - mg_default_model_weights), where);
    read_weights(*impl, st, where);
    return Model(std::move(impl));
  }();
  return model;
#else
  throw ModelError(
      "this matgraph was built without a default model (libmatgraph/data/models/default was missing); pass a model "
      "folder");
#endif
}

}  // namespace matgraph
