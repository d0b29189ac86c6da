#pragma once
// Internal to the library: the one Adam optimiser, shared by training (models) and parameter
// fitting (optim). A utility on ATen below both areas (it knows nothing of models or graphs), so
// neither depends on the other.
#include <ATen/ATen.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace matgraph::core_detail {

/// Adam (Kingma and Ba) over a fixed list of tensors, with AdamW's decoupled weight decay (on
/// matrices only). One step, for every tensor p with a gradient g:
///     m <- b1 m + (1 - b1) g,   v <- b2 v + (1 - b2) g^2,   t <- t + 1
///     l  = lr * lr_scale[i]                              (1 where lr_scale is shorter)
///     p <- p (1 - l wd)                                  (when wd > 0 and p has 2+ dimensions)
///     p <- p - (l / (1 - b1^t)) * (m * s) / (sqrt(v / (1 - b2^t)) + eps)
/// with s = elem_scale[i] (element-wise; 1 where elem_scale is shorter). The members are public
/// so that training can save and resume the optimiser state.
struct Adam {
  struct Options {
    double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
    bool finite_grads = false;  ///< treat non-finite gradient values as 0
  };

  std::vector<at::Tensor> params, m, v;  // m, v: zeros shaped like params at the start
  std::int64_t t = 0;                    // steps taken
  Options opt;

  Adam(std::vector<at::Tensor> ps, const Options& o) : params(std::move(ps)), opt(o) {
    for (const at::Tensor& p : params) {
      m.push_back(at::zeros_like(p));
      v.push_back(at::zeros_like(p));
    }
  }

  /// One update of every tensor that has a gradient (the others are left alone).
  void step(double lr, double weight_decay = 0.0, const std::vector<double>& lr_scale = {},
            const std::vector<at::Tensor>& elem_scale = {}) {
    at::NoGradGuard ng;
    ++t;
    const double b1 = opt.beta1, b2 = opt.beta2;
    const double c1 = 1.0 - std::pow(b1, static_cast<double>(t)), c2 = 1.0 - std::pow(b2, static_cast<double>(t));
    for (std::size_t i = 0; i < params.size(); ++i) {
      at::Tensor& p = params[i];
      if (!p.grad().defined()) continue;
      const at::Tensor g = opt.finite_grads ? at::nan_to_num(p.grad(), 0.0, 0.0, 0.0) : p.grad();
      m[i].mul_(b1).add_(g, 1.0 - b1);
      v[i].mul_(b2).addcmul_(g, g, 1.0 - b2);
      const double l = lr * (i < lr_scale.size() ? lr_scale[i] : 1.0);
      if (weight_decay > 0 && p.dim() >= 2) p.mul_(1.0 - l * weight_decay);
      const at::Tensor denom = (v[i] / c2).sqrt_().add_(opt.eps);
      if (i < elem_scale.size()) p.addcdiv_(m[i] * elem_scale[i], denom, -l / c1);
      else p.addcdiv_(m[i], denom, -l / c1);
    }
  }
};

}  // namespace matgraph::core_detail
