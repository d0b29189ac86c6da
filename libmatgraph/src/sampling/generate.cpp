// generate: sample graphs for a prompt, keep the usable ones, evaluate, render, rank.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "matgraph/encode.hpp"
#include "matgraph/io.hpp"
#include "matgraph/render.hpp"
#include "matgraph/sampling.hpp"

namespace matgraph {

GenerateResult generate(const Model& m, const at::Tensor& image, const GenerateOptions& o) {
  using Clock = std::chrono::steady_clock;
  if (o.count < 1) throw Error("generate: count must be positive");
  if (o.resolution < 16 || o.rank_resolution < 16) throw Error("generate: resolutions must be at least 16");
  const auto encoder = make_encoder(m.encoder());
  if (encoder->dim() != m.condition_dim())
    throw ModelError(fmt::format("generate: encoder '{}' gives {} numbers, the model reads {}", m.encoder(), encoder->dim(), m.condition_dim()));
  at::Tensor prompt;
  if (image.defined()) {
    if (image.dim() != 3 || (image.size(0) != 3 && image.size(0) != 4) || image.size(1) < 16 || image.size(2) < 16)
      throw EvalError(fmt::format("generate: the prompt must be a 3 x H x W image of at least 16 px, got {}", fmt::join(image.sizes(), "x")));
    prompt = encoder->encode(image.to(at::kFloat).narrow(0, 0, 3).unsqueeze(0));  // 1 x dim
  }
  const int attempts = o.max_attempts > 0 ? o.max_attempts : 3 * o.count;
  GenerateResult res;
  for (int round = 0; res.sampled < attempts && static_cast<int>(res.materials.size()) < o.count; ++round) {
    SampleOptions so;
    so.count = std::min(o.batch, attempts - res.sampled);
    so.batch = o.batch;
    so.top_p = o.top_p;
    so.seed = o.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(round);
    const auto t0 = Clock::now();
    auto samples = sample_graphs(m, prompt, so);
    res.sample_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    const auto t1 = Clock::now();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::int64_t index = res.sampled + static_cast<std::int64_t>(i);
      SampledGraph& s = samples[i];
      std::string why = s.ok ? std::string() : s.error;
      GeneratedMaterial g;
      if (why.empty()) why = check_generated(s.graph, o.resolution, &g.maps);
      if (!why.empty()) {
        ++res.invalid;
        res.invalid_reasons.push_back(fmt::format("sample {}: {}", index, why));
        continue;
      }
      if (static_cast<int>(res.materials.size()) >= o.count) continue;
      g.graph = std::move(s.graph);
      g.graph.name = fmt::format("generated_{}", index);
      g.sample = index;
      g.render = render(g.maps)[0];
      if (prompt.defined()) {
        at::Tensor r = o.rank_resolution == o.resolution ? g.render : resize_image(g.render, o.rank_resolution);
        g.distance = descriptor_distances(prompt, encoder->encode(r.unsqueeze(0))).item<double>();
      }
      res.materials.push_back(std::move(g));
    }
    res.sampled += static_cast<int>(samples.size());
    res.evaluate_seconds += std::chrono::duration<double>(Clock::now() - t1).count();
    if (o.progress && !o.progress(static_cast<int>(res.materials.size()), res.sampled)) break;
  }
  if (prompt.defined())
    std::stable_sort(res.materials.begin(), res.materials.end(),
                     [](const GeneratedMaterial& a, const GeneratedMaterial& b) { return a.distance < b.distance; });
  return res;
}

}  // namespace matgraph
