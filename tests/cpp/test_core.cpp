// The core utilities every area shares: hashes and mixers (whose values datasets, seeds and the
// default model depend on), the Adam update, the scoped thread setting and the worker pool.
#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/adam.hpp"
#include "core/hash.hpp"
#include "core/workers.hpp"
#include "matgraph/core.hpp"

using namespace matgraph;
using namespace matgraph::core_detail;

// Every expected value below was computed with the copies these functions replaced (dataset's
// fnv1a and mix, sbs's splitmix and hash_string, NodeContext::seed, the texture descriptor's
// generator), before they were replaced.
TEST_CASE("hashes and mixers keep the values datasets and seeds were made with", "[core]") {
  CHECK(fnv1a("") == 1469598103934665603ull);
  CHECK(fnv1a("a") == 4953267810257967366ull);
  CHECK(fnv1a("foobar") == 9870438755804841970ull);
  CHECK(fnv1a("levels", fnv1a("|", fnv1a("perlin"))) == 13269592623256913096ull);
  static_assert(fnv1a("a") == 4953267810257967366ull, "usable at compile time");

  CHECK(mix(0, 0) == 16294208416658607535ull);
  CHECK(mix(42, fnv1a("bricks_001")) == 6580942487190719543ull);
  CHECK(mix(0xFFFFFFFFFFFFFFFFull, 0xA5A5F00Dull) == 13975242849977543985ull);

  CHECK(splitmix64(0) == 16294208416658607535ull);  // splitmix64's published first output
  CHECK(splitmix64(1) == 10451216379200822465ull);
  CHECK(splitmix64(0x123456789ABCDEFull) == 1547611027431991965ull);

  // NodeContext::seed: mix64 of (node seed, graph seed), 31 bits.
  auto node_seed = [](std::int64_t r, std::int64_t off) {
    const std::uint64_t z =
        mix64(static_cast<std::uint64_t>(r) * kGoldenGamma + static_cast<std::uint64_t>(off) * kMixMul1 + kMixMul2);
    return static_cast<std::int64_t>(z & 0x7FFFFFFFull);
  };
  CHECK(node_seed(0, 0) == 666012609);
  CHECK(node_seed(7, 3) == 638656911);
  CHECK(node_seed(-1, 123456) == 1310346667);

  SplitMix64 g(2024);
  CHECK(g.next() == 11487996472437173461ull);
  CHECK(g.next() == 1793612131670815442ull);
  CHECK(g.next() == 5507758030568793471ull);

  // The dataset's Rng: its state chained through mix.
  std::uint64_t s = 5;
  for (std::uint64_t want : {11624505650912054329ull, 12647230397387965932ull, 998474361530662404ull}) {
    s = mix(s, 0x2545F4914F6CDD1Dull);
    CHECK(s == want);
  }
  SplitMix64 u(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    REQUIRE(x > 0.0);
    REQUIRE(x < 1.0);
  }
}

namespace {

// Adam by hand, one scalar at a time, in double precision.
struct HandAdam {
  double b1, b2, eps, m = 0, v = 0;
  int t = 0;
  double step(double p, double g, double lr, double wd, bool matrix, double s = 1.0) {
    ++t;
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g * g;
    if (wd > 0 && matrix) p *= 1 - lr * wd;
    const double mh = m / (1 - std::pow(b1, t)), vh = v / (1 - std::pow(b2, t));
    return p - lr * s * mh / (std::sqrt(vh) + eps);
  }
};

}  // namespace

TEST_CASE("Adam matches hand-computed steps (moments, bias correction, weight decay, scales)", "[core]") {
  const auto dbl = at::TensorOptions().dtype(at::kDouble);
  at::Tensor w = at::tensor({0.5, -1.0, 2.0, 0.25}, dbl).view({2, 2}).requires_grad_(true);  // a matrix: decayed
  at::Tensor b = at::tensor({0.3, -0.7}, dbl).requires_grad_(true);                          // a vector: not decayed
  at::Tensor nograd = at::tensor({1.0}, dbl).requires_grad_(true);                           // no gradient: untouched
  Adam adam({w, b, nograd}, {0.9, 0.99, 1e-8, false});
  const std::vector<double> scale = {1.0, 0.5};
  std::vector<HandAdam> hw(4, HandAdam{0.9, 0.99, 1e-8}), hb(2, HandAdam{0.9, 0.99, 1e-8});
  std::vector<double> pw = {0.5, -1.0, 2.0, 0.25}, pb = {0.3, -0.7};
  for (int step = 0; step < 5; ++step) {
    const double lr = 0.01 * (step + 1);
    // loss = sum(w^3) + sum(b^2 * (step + 1)): gradients 3 w^2 and 2 b (step + 1)
    at::Tensor loss = w.pow(3).sum() + (b * b).sum() * (step + 1);
    if (w.grad().defined()) w.mutable_grad().zero_();
    if (b.grad().defined()) b.mutable_grad().zero_();
    loss.backward();
    for (int i = 0; i < 4; ++i) pw[i] = hw[i].step(pw[i], 3 * pw[i] * pw[i], lr, 0.1, true);
    for (int i = 0; i < 2; ++i) pb[i] = hb[i].step(pb[i], 2 * pb[i] * (step + 1), lr * scale[1], 0.1, false);
    adam.step(lr, 0.1, scale);
    CHECK(adam.t == step + 1);
    for (int i = 0; i < 4; ++i) CHECK(w.view({-1})[i].item<double>() == Approx(pw[i]).epsilon(1e-12));
    for (int i = 0; i < 2; ++i) CHECK(b[i].item<double>() == Approx(pb[i]).epsilon(1e-12));
  }
  CHECK(nograd.item<double>() == 1.0);

  // Element-wise scales, Adam's default betas, and non-finite gradients read as 0.
  at::Tensor u = at::tensor({0.2, 0.8, 0.5}, dbl).view({1, 3}).requires_grad_(true);
  const at::Tensor s = at::tensor({1.0, 0.25, 0.5}, dbl).view({1, 3});
  Adam fit({u}, {0.9, 0.999, 1e-8, true});
  std::vector<HandAdam> hu(3, HandAdam{0.9, 0.999, 1e-8});
  std::vector<double> pu = {0.2, 0.8, 0.5};
  const double sv[3] = {1.0, 0.25, 0.5};
  for (int step = 0; step < 4; ++step) {
    u.mutable_grad() = at::tensor({1.0, -2.0, step == 1 ? NAN : 0.5}, dbl).view({1, 3});
    for (int i = 0; i < 3; ++i) {
      const double g = i == 2 ? (step == 1 ? 0.0 : 0.5) : (i == 0 ? 1.0 : -2.0);
      pu[i] = hu[i].step(pu[i], g, 0.05, 0.0, false, sv[i]);
    }
    fit.step(0.05, 0.0, {}, {s});
    for (int i = 0; i < 3; ++i) CHECK(u[0][i].item<double>() == Approx(pu[i]).epsilon(1e-12));
  }
}

TEST_CASE("ScopedNumThreads sets the thread count for its scope only", "[core]") {
  set_num_threads(2);
  REQUIRE(num_threads() == 2);
  {
    ScopedNumThreads one(1);
    CHECK(num_threads() == 1);
    {
      ScopedNumThreads keep(0);  // 0: no change
      CHECK(num_threads() == 1);
    }
    CHECK(num_threads() == 1);
  }
  CHECK(num_threads() == 2);
  try {
    ScopedNumThreads three(3);
    CHECK(num_threads() == 3);
    throw std::runtime_error("unwind");
  } catch (const std::runtime_error&) {
  }
  CHECK(num_threads() == 2);
  set_num_threads(0);
}

TEST_CASE("for_each_parallel runs every item once, restores the thread count and rethrows", "[core]") {
  set_num_threads(2);
  for (int workers : {1, 3, 8}) {
    std::mutex mu;
    std::multiset<std::size_t> seen;
    std::atomic<int> threads_in_items{0};
    for_each_parallel(20, workers, [&](std::size_t i) {
      if (at::get_num_threads() != 1) ++threads_in_items;
      std::lock_guard<std::mutex> lock(mu);
      seen.insert(i);
      return true;
    });
    CHECK(seen.size() == 20);
    CHECK(std::set<std::size_t>(seen.begin(), seen.end()).size() == 20);
    CHECK(threads_in_items == 0);  // one intra-op thread inside the pool (the calling thread's)
    CHECK(num_threads() == 2);
  }
  std::atomic<int> ran{0};
  for_each_parallel(100, 1, [&](std::size_t i) {
    ++ran;
    return i < 9;  // false stops the pool
  });
  CHECK(ran == 10);
  CHECK_THROWS_WITH(for_each_parallel(50, 4,
                                      [&](std::size_t i) -> bool {
                                        if (i == 7) throw Error("item 7 failed");
                                        return true;
                                      }),
                    "item 7 failed");
  CHECK(num_threads() == 2);
  for_each_parallel(0, 4, [&](std::size_t) -> bool { throw Error("never called"); });
  set_num_threads(0);
}
