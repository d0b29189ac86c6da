// Encoding speed of the condition encoders: milliseconds per image (one at a time and in batches
// of 32, at 128 and 1024 px) and per text prompt. Prints a table; docs/performance.md records it.
//   build/bin/matgraph_bench_encode [--threads T] [--repeat N]
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>

#include "matgraph/matgraph.hpp"

using namespace matgraph;

namespace {

template <class F>
double ms_per_call(F&& f, int repeat) {
  f();  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeat; ++i) f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / repeat;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0, repeat = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
  }
  set_num_threads(threads);
  fmt::print("threads {}  repeat {}\n", num_threads(), repeat);
  fmt::print("{:<10} {:<28} {:>12}\n", "encoder", "input", "ms per item");
  const at::Tensor photo = read_image(std::string(MATGRAPH_SOURCE_DIR) + "/examples/prompts/bricks_photo.png");
  for (const char* name : {"texture", "learned"}) {
    std::unique_ptr<Encoder> enc;
    try {
      enc = make_encoder(name);
    } catch (const Error& e) {
      fmt::print("{:<10} unavailable: {}\n", name, e.what());
      continue;
    }
    for (const std::int64_t side : {128, 1024}) {
      const at::Tensor one = resize_image(photo.narrow(0, 0, 3), side).unsqueeze(0).contiguous();
      fmt::print("{:<10} {:<28} {:>12.2f}\n", name, fmt::format("1 image, {} px", side),
                 ms_per_call([&] { enc->encode(one); }, repeat));
    }
    const at::Tensor batch = resize_image(photo.narrow(0, 0, 3), 128).unsqueeze(0).repeat({32, 1, 1, 1}).contiguous();
    fmt::print("{:<10} {:<28} {:>12.2f}\n", name, "batch of 32 images, 128 px",
               ms_per_call([&] { enc->encode(batch); }, std::max(1, repeat / 4)) / 32.0);
    if (enc->has_text()) {
      fmt::print("{:<10} {:<28} {:>12.3f}\n", name, "1 text (\"weathered red bricks\")",
                 ms_per_call([&] { enc->encode_text({"weathered red bricks"}); }, repeat * 10));
      std::vector<std::string> many(64, "white marble with grey veins, polished");
      fmt::print("{:<10} {:<28} {:>12.3f}\n", name, "batch of 64 texts",
                 ms_per_call([&] { enc->encode_text(many); }, repeat) / 64.0);
      fmt::print("{:<10} {:<28} {:>12.3f}\n", name, "1 text through the prior",
                 ms_per_call([&] { enc->prior({"weathered red bricks"}, enc->prior_target()); }, repeat * 10));
    }
  }
  return 0;
}
