#pragma once
// The normalised parameter space of an optimisation: every free continuous parameter as a leaf
// tensor u in [0, 1], mapped to its range (internal to the optim area).

#include <ATen/ATen.h>

#include <string>
#include <vector>

#include "matgraph/eval.hpp"

namespace matgraph::optim_detail {

class ParamSpace {
 public:
  /// Every continuous parameter of every node, except `frozen` keys and those with an empty range.
  ParamSpace(const Graph& g, const std::vector<std::string>& frozen, const Registry& reg);

  /// The leaves (1 x n each, requires_grad) that the optimiser updates.
  std::vector<at::Tensor>& leaves() { return u_; }
  const std::vector<std::string>& keys() const { return keys_; }
  /// The parameter values lo + u (hi - lo) as overrides (differentiable in the leaves).
  ParameterSet values() const;
  /// Clamps every leaf to [0, 1] in place (after an optimiser step).
  void project();
  /// Detached copies of the leaves (to remember the best point) and their restoration.
  std::vector<at::Tensor> snapshot() const;
  void restore(const std::vector<at::Tensor>& s);
  /// Per-element step scale of leaf i (1 x n) in (0, 1]: ranges much wider than the value's own
  /// magnitude (rotation -360..360 at 0, offsets -10..10) take steps of about 2 max(|v|, 1) units
  /// instead of a fixed fraction of the whole range.
  const at::Tensor& step_scale(std::size_t i) const { return scale_.at(i); }
  std::vector<at::Tensor> step_scales() const { return scale_; }
  /// The range width of every element of leaf i (1 x n; 0 where the range is empty).
  const at::Tensor& span(std::size_t i) const { return span_.at(i); }

 private:
  std::vector<std::string> keys_;
  std::vector<at::Tensor> u_, lo_, span_, scale_;
};

}  // namespace matgraph::optim_detail
