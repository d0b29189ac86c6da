// generate: sample graphs for a prompt (image, text or none), keep the usable ones, rank them
// against the prompt at the ranking resolution (learned embedding cosine, condition-vector
// distance, or both), then evaluate and render the closest at the output resolution.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "core/hash.hpp"
#include "matgraph/encode.hpp"
#include "matgraph/io.hpp"
#include "matgraph/render.hpp"
#include "matgraph/sampling.hpp"

namespace matgraph {

std::pair<int, int> generate_budget(const GenerateOptions& o, bool with_prompt) {
  const int wanted = std::max(o.count, o.candidates > 0 ? o.candidates : (with_prompt ? 2 * o.count : o.count));
  return {wanted, o.max_attempts > 0 ? o.max_attempts : 3 * wanted};
}

void check_rank_name(const std::string& rank) {
  if (rank != "auto" && rank != "embedding" && rank != "descriptor" && rank != "combined")
    throw Error(fmt::format("unknown ranking '{}' (auto, embedding, descriptor or combined)", rank));
}

namespace {

// The learned encoder for text and ranking, or null when none is available (no embedded weights)
// and none is needed.
std::unique_ptr<Encoder> learned_encoder(const GenerateOptions& o, bool needed) {
  try {
    return make_encoder("learned", EncoderOptions{o.encoder_weights});
  } catch (const ModelError&) {
    if (needed || !o.encoder_weights.empty()) throw;
    return nullptr;
  }
}

// Places (0 = first) of the values in ascending order.
std::vector<double> places(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> out(v.size());
  for (std::size_t r = 0; r < idx.size(); ++r) out[idx[r]] = static_cast<double>(r);
  return out;
}

}  // namespace

GenerateResult generate(const Model& m, const at::Tensor& image, const GenerateOptions& o) {
  Prompt p;
  p.image = image;
  return generate(m, p, o);
}

GenerateResult generate(const Model& m, const Prompt& pr, const GenerateOptions& o) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  if (o.count < 1) throw Error("generate: count must be positive");
  if (o.candidates < 0 || o.max_attempts < 0) throw Error("generate: candidates and max_attempts must not be negative");
  if (o.resolution < 16 || o.rank_resolution < 16) throw Error("generate: resolutions must be at least 16");
  check_rank_name(o.rank);
  if (pr.image.defined() && !pr.text.empty()) throw EvalError("generate: give an image or a text prompt, not both");
  const bool text = !pr.text.empty();
  // The model's own encoder (with the weights it was trained on: check_encoder refuses others),
  // and the texture descriptor that the "descriptor" ranking compares.
  const auto encoder = make_encoder(m.encoder(), EncoderOptions{o.encoder_weights});
  m.check_encoder(*encoder, "generate");
  const auto texture = m.encoder() == "texture" ? std::unique_ptr<Encoder>() : make_encoder("texture");
  const Encoder& descriptor = texture ? *texture : *encoder;
  // The learned encoder: needed for text (its embedding ranks the candidates) and for embedding
  // ranking.
  const bool want_embedding = o.rank == "embedding" || o.rank == "combined";
  std::unique_ptr<Encoder> learned;
  if (!pr.empty()) learned = learned_encoder(o, want_embedding || text);
  // "auto": text prompts by embedding (the ranking that reads the text itself); image prompts by
  // both orders, which measured as close as the descriptor alone by the style loss while bringing
  // in what the prompt shows (docs/encoder.md, "Ranking").
  const std::string rank = pr.empty()           ? ""
                           : o.rank != "auto"   ? o.rank
                           : !learned           ? "descriptor"
                           : pr.image.defined() ? "combined"
                                                : "embedding";

  at::Tensor prompt, prompt_descriptor, prompt_embedding;  // condition (1 x dim), texture descriptor, embedding
  if (pr.image.defined()) {
    const at::Tensor& image = pr.image;
    if (image.dim() != 3 || image.size(0) < 1 || image.size(0) > 4 || image.size(1) < 16 || image.size(2) < 16)
      throw EvalError(
          fmt::format("generate: the prompt must be a C x H x W image (C = 1 to 4) of at least 16 x 16 px, got {}",
                      fmt::join(image.sizes(), "x")));
    // Grey (and grey + alpha) prompts are read as colour; alpha is ignored.
    at::Tensor img = rgb_image(image.to(at::kFloat)).unsqueeze(0);
    if (!at::isfinite(img).all().item<bool>()) throw EvalError("generate: the prompt image has non-finite values");
    prompt = encoder->encode(img);  // 1 x dim
    prompt_descriptor = texture ? texture->encode(img) : prompt;
    if (learned) prompt_embedding = learned->encode(img);
  } else if (text) {
    prompt_words(pr.text);  // a clear error for an unusable prompt, before anything else
    const bool has_prior = learned->prior_target() == descriptor.name();
    if (encoder->has_text()) prompt = encoder->encode_text({pr.text});
    else {
      if (learned->prior_target() != m.encoder())
        throw ModelError(
            fmt::format("generate: the learned encoder's prior predicts '{}' vectors, the model reads '{}'",
                        learned->prior_target().empty() ? "no" : learned->prior_target(), m.encoder()));
      prompt = learned->prior({pr.text}, m.encoder());
    }
    if (rank != "embedding") {
      if (!has_prior)
        throw ModelError(
            fmt::format("generate: ranking '{}' compares texture descriptors, and the learned encoder "
                        "holds no prior that predicts one from text (use --rank embedding)",
                        rank));
      prompt_descriptor = texture ? learned->prior({pr.text}, descriptor.name()) : prompt;
    }
    prompt_embedding = learned->encode_text({pr.text});
  }
  const auto [wanted, attempts] = generate_budget(o, prompt.defined());
  GenerateResult res;
  res.rank = rank;
  res.condition = prompt;
  std::vector<GeneratedMaterial> pool;
  for (int round = 0; res.sampled < attempts && static_cast<int>(pool.size()) < wanted; ++round) {
    SampleOptions so;
    so.count = std::min(o.batch, attempts - res.sampled);
    so.batch = o.batch;
    so.top_p = o.top_p;
    so.guidance = o.guidance;
    so.param_guidance = o.param_guidance;
    so.seed = o.seed * core_detail::kGoldenGamma + static_cast<std::uint64_t>(round);
    auto t0 = Clock::now();
    auto samples = sample_graphs(m, prompt, so);
    res.sample_seconds += since(t0);
    t0 = Clock::now();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::int64_t index = res.sampled + static_cast<std::int64_t>(i);
      SampledGraph& s = samples[i];
      GeneratedMaterial g;
      std::string why = s.ok ? std::string() : s.error;
      if (why.empty()) why = check_generated(s.graph, o.rank_resolution, &g.maps);
      if (!why.empty()) {
        ++res.invalid;
        res.invalid_reasons.push_back(fmt::format("sample {}: {}", index, why));
        continue;
      }
      if (static_cast<int>(pool.size()) >= wanted) continue;
      g.graph = std::move(s.graph);
      g.graph.name = fmt::format("generated_{}", index);
      g.sample = index;
      if (prompt.defined()) {
        const at::Tensor rendered = render(g.maps);
        if (rank != "embedding")
          g.descriptor_distance = descriptor_distances(prompt_descriptor, descriptor.encode(rendered)).item<double>();
        if (prompt_embedding.defined())
          g.embedding_similarity = cosine_similarities(prompt_embedding, learned->encode(rendered)).item<double>();
      }
      pool.push_back(std::move(g));
    }
    res.sampled += static_cast<int>(samples.size());
    res.evaluate_seconds += since(t0);
    if (o.progress && !o.progress(static_cast<int>(pool.size()), res.sampled)) break;
  }
  res.candidates = static_cast<int>(pool.size());
  if (prompt.defined()) {
    std::vector<double> desc, emb;
    for (const GeneratedMaterial& g : pool) {
      desc.push_back(g.descriptor_distance);
      emb.push_back(1.0 - g.embedding_similarity);
    }
    const std::vector<double> pd = places(desc), pe = places(emb);
    for (std::size_t i = 0; i < pool.size(); ++i)
      pool[i].distance = rank == "descriptor" ? desc[i] : rank == "embedding" ? emb[i] : pd[i] + pe[i] + 1e-3 * pe[i];
    std::stable_sort(pool.begin(), pool.end(),
                     [](const GeneratedMaterial& a, const GeneratedMaterial& b) { return a.distance < b.distance; });
  }
  if (static_cast<int>(pool.size()) > o.count) pool.resize(static_cast<std::size_t>(o.count));
  const auto t0 = Clock::now();
  for (GeneratedMaterial& g : pool) {
    if (o.resolution != o.rank_resolution) {
      EvalOptions eo;
      eo.resolution = o.resolution;
      g.maps = evaluate(g.graph, eo);
    }
    g.render = render(g.maps)[0];
  }
  res.evaluate_seconds += since(t0);
  res.materials = std::move(pool);
  return res;
}

}  // namespace matgraph
