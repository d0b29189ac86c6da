// generate: sample graphs for a prompt, keep the usable ones, rank them by descriptor distance at
// the ranking resolution, then evaluate and render the closest at the output resolution.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>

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

GenerateResult generate(const Model& m, const at::Tensor& image, const GenerateOptions& o) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  if (o.count < 1) throw Error("generate: count must be positive");
  if (o.candidates < 0 || o.max_attempts < 0) throw Error("generate: candidates and max_attempts must not be negative");
  if (o.resolution < 16 || o.rank_resolution < 16) throw Error("generate: resolutions must be at least 16");
  const auto encoder = make_encoder(m.encoder());
  if (encoder->dim() != m.condition_dim())
    throw ModelError(fmt::format("generate: encoder '{}' gives {} numbers, the model reads {}", m.encoder(),
                                 encoder->dim(), m.condition_dim()));
  at::Tensor prompt;
  if (image.defined()) {
    if (image.dim() != 3 || (image.size(0) != 3 && image.size(0) != 4) || image.size(1) < 16 || image.size(2) < 16)
      throw EvalError(fmt::format("generate: the prompt must be a 3 x H x W image of at least 16 px, got {}",
                                  fmt::join(image.sizes(), "x")));
    prompt = encoder->encode(image.to(at::kFloat).narrow(0, 0, 3).unsqueeze(0));  // 1 x dim
  }
  const auto [wanted, attempts] = generate_budget(o, prompt.defined());
  GenerateResult res;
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
      if (prompt.defined()) g.distance = descriptor_distances(prompt, encoder->encode(render(g.maps))).item<double>();
      pool.push_back(std::move(g));
    }
    res.sampled += static_cast<int>(samples.size());
    res.evaluate_seconds += since(t0);
    if (o.progress && !o.progress(static_cast<int>(pool.size()), res.sampled)) break;
  }
  res.candidates = static_cast<int>(pool.size());
  if (prompt.defined())
    std::stable_sort(pool.begin(), pool.end(),
                     [](const GeneratedMaterial& a, const GeneratedMaterial& b) { return a.distance < b.distance; });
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
