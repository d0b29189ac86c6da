// Nucleus (top-p) sampling over the valid tokens.
#include <ATen/ATen.h>
#include <algorithm>

#include <cmath>
#include <limits>
#include <numeric>

#include "sampling/internal.hpp"

namespace matgraph::sampling_detail {

int nucleus(const float* logits, const std::vector<char>& allowed, double top_p, double temperature,
            std::mt19937_64& rng) {
  std::vector<int> idx;
  for (std::size_t i = 0; i < allowed.size(); ++i)
    if (allowed[i] && std::isfinite(logits[i])) idx.push_back(static_cast<int>(i));
  if (idx.empty()) {
    for (std::size_t i = 0; i < allowed.size(); ++i)  // every allowed logit at -inf: treat them alike
      if (allowed[i]) idx.push_back(static_cast<int>(i));
    if (idx.empty()) return -1;
    std::uniform_int_distribution<std::size_t> pick(0, idx.size() - 1);
    return idx[pick(rng)];
  }
  if (idx.size() == 1) return idx[0];
  const double t = temperature > 1e-6 ? temperature : 1e-6;
  double mx = -1e300;
  for (int i : idx) mx = std::max(mx, static_cast<double>(logits[i]) / t);
  std::vector<std::pair<double, int>> p;
  p.reserve(idx.size());
  double sum = 0.0;
  for (int i : idx) {
    const double e = std::exp(static_cast<double>(logits[i]) / t - mx);
    p.emplace_back(e, i);
    sum += e;
  }
  // Descending probability; ties by index so the order is the same everywhere.
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  double cum = 0.0;
  std::size_t keep = 0;
  while (keep < p.size()) {
    cum += p[keep].first / sum;
    ++keep;
    if (cum >= top_p) break;
  }
  double kept = 0.0;
  for (std::size_t k = 0; k < keep; ++k) kept += p[k].first;
  std::uniform_real_distribution<double> u(0.0, kept);
  double r = u(rng);
  for (std::size_t k = 0; k < keep; ++k) {
    r -= p[k].first;
    if (r <= 0) return p[k].second;
  }
  return p[keep - 1].second;
}

at::Tensor guided(const at::Tensor& lc, const at::Tensor& lu, double w) {
  if (!lu.defined()) return lc.contiguous();
  at::Tensor g = lu + (lc - lu) * w;
  return at::where(at::isfinite(lc) & at::isfinite(lu), g, at::full({}, -std::numeric_limits<float>::infinity()))
      .contiguous();
}

}  // namespace matgraph::sampling_detail
