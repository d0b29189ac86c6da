// Sampling speed of the generative models: seconds per graph at batch 1 and batch 32 (and the
// time of each stage), unconditional and for an image prompt. Prints a table; docs/performance.md
// records it.
//   build/bin/matgraph_bench_generate [--model DIR] [--graphs N] [--threads T] [--guidance W]
//       [--param-guidance W]
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "matgraph/matgraph.hpp"

using namespace matgraph;

int main(int argc, char** argv) {
  std::string model_dir;
  int graphs = 64, threads = 0;
  double guidance = 1.0, param_guidance = 1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--model")) model_dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--graphs")) graphs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--guidance")) guidance = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--param-guidance")) param_guidance = std::atof(argv[i + 1]);
  }
  set_num_threads(threads);
  std::unique_ptr<Model> own;
  if (!model_dir.empty()) own = std::make_unique<Model>(Model::load(model_dir));
  const Model& m = own ? *own : Model::default_model();
  const auto enc = make_encoder(m.encoder());
  const at::Tensor prompt =
      enc->encode(read_image(std::string(MATGRAPH_SOURCE_DIR) + "/examples/prompts/bricks_photo.png"));
  fmt::print("threads {}  model {}\n", num_threads(), model_dir.empty() ? "default" : model_dir);
  fmt::print("{:<14} {:>6} {:>7} {:>9} {:>8} {:>8} {:>8} {:>8} {:>6}\n", "condition", "batch", "graphs", "s/graph",
             "nodes", "edges", "params", "total s", "ok");
  for (const bool conditioned : {false, true})
    for (const int batch : {1, 32}) {
      SampleOptions o;
      o.batch = batch;
      o.count = batch == 1 ? std::max(4, graphs / 8) : graphs;
      o.seed = 1;
      if (conditioned) o.guidance = guidance, o.param_guidance = param_guidance;
      SampleTimings t;
      o.timings = &t;
      sample_graphs(m, conditioned ? prompt : at::Tensor(), {.count = 2, .batch = 2});  // warm-up
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = sample_graphs(m, conditioned ? prompt : at::Tensor(), o);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      int ok = 0;
      for (const auto& g : s) ok += g.ok;
      fmt::print("{:<14} {:>6} {:>7} {:>9.4f} {:>8.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>6}\n",
                 conditioned ? (guidance == 1.0 && param_guidance == 1.0
                                    ? std::string("image")
                                    : fmt::format("image w={}/{}", guidance, param_guidance))
                             : std::string("unconditional"),
                 batch, o.count, secs / o.count, t.nodes, t.edges, t.params, secs, ok);
    }
  return 0;
}
