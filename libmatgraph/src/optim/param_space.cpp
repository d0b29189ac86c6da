// The normalised parameter space (the Adam update is core/adam.hpp).
#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "optim/param_space.hpp"

namespace matgraph::optim_detail {

ParamSpace::ParamSpace(const Graph& g, const std::vector<std::string>& frozen, const Registry& reg) {
  const std::set<std::string> skip(frozen.begin(), frozen.end());
  const ParameterSet current = parameters_of(g, /*continuous_only=*/true, false, reg);
  for (const auto& n : g.nodes()) {
    const NodeType& t = reg.at(n.type);
    for (const auto& d : t.params) {
      if (!d.continuous()) continue;
      const std::string key = ParameterSet::key(n.id, d.name);
      if (skip.count(key)) continue;
      const at::Tensor v = current.values.at(key).to(at::kDouble);
      const std::int64_t count = v.size(1);
      std::vector<double> lo(count), hi(count);
      bool any = false;
      for (std::int64_t i = 0; i < count; ++i) {
        const int col = static_cast<int>(i % std::max(1, d.width));
        lo[i] = d.column_min(col);
        hi[i] = d.column_max(col);
        const double x = v[0][i].item<double>();
        lo[i] = std::min(lo[i], x);  // a stored value outside the documented range widens it
        hi[i] = std::max(hi[i], x);
        if (hi[i] - lo[i] < 1e-12) hi[i] = lo[i];
        else any = true;
      }
      if (!any || count == 0) continue;
      at::Tensor L = at::tensor(lo, at::kDouble).view({1, count});
      at::Tensor S = at::tensor(hi, at::kDouble).view({1, count}) - L;
      at::Tensor u = at::where(S > 0, (v - L) / S.clamp_min(1e-30), at::zeros_like(v)).clamp(0.0, 1.0);
      at::Tensor scale = at::minimum(at::ones_like(v), 2.0 * v.abs().clamp_min(1.0) / S.clamp_min(1e-30));
      keys_.push_back(key);
      scale_.push_back(scale.to(at::kFloat));
      lo_.push_back(L.to(at::kFloat));
      span_.push_back(S.to(at::kFloat));
      u_.push_back(u.to(at::kFloat).requires_grad_(true));
    }
  }
}

ParameterSet ParamSpace::values() const {
  ParameterSet p;
  for (std::size_t i = 0; i < keys_.size(); ++i) p.values[keys_[i]] = lo_[i] + u_[i] * span_[i];
  return p;
}

void ParamSpace::project() {
  at::NoGradGuard ng;
  for (auto& u : u_) u.clamp_(0.0, 1.0);
}

std::vector<at::Tensor> ParamSpace::snapshot() const {
  std::vector<at::Tensor> s;
  for (const auto& u : u_) s.push_back(u.detach().clone());
  return s;
}

void ParamSpace::restore(const std::vector<at::Tensor>& s) {
  at::NoGradGuard ng;
  for (std::size_t i = 0; i < u_.size(); ++i) u_[i].copy_(s[i]);
}

}  // namespace matgraph::optim_detail
