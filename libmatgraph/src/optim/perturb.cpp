// Parameter perturbation and distance in the normalised space (parameter-recovery experiments).
#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include "matgraph/optim.hpp"
#include "optim/param_space.hpp"

namespace matgraph {

Graph perturb_parameters(const Graph& graph, double amount, std::int64_t seed, const std::vector<std::string>& frozen,
                         const Registry& reg) {
  if (!(amount >= 0.0 && amount <= 1.0))
    throw EvalError(fmt::format("perturb: amount must be in [0, 1], got {}", amount));
  optim_detail::ParamSpace space(graph, frozen, reg);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(static_cast<std::uint64_t>(seed) + 977);
  {
    at::NoGradGuard ng;
    for (std::size_t i = 0; i < space.leaves().size(); ++i) {
      at::Tensor& u = space.leaves()[i];
      u.add_(at::rand(u.sizes(), gen, u.options()).mul_(2.0 * amount).sub_(amount).mul_(space.step_scale(i)));
    }
  }
  space.project();
  Graph out = graph;
  apply_parameters(out, space.values(), 0, reg);
  return out;
}

double parameter_distance(const Graph& a, const Graph& b, const Registry& reg) {
  optim_detail::ParamSpace sa(a, {}, reg);
  if (a.nodes().size() != b.nodes().size()) throw EvalError("parameter_distance: the graphs have different nodes");
  for (std::size_t i = 0; i < a.nodes().size(); ++i)
    if (a.nodes()[i].id != b.nodes()[i].id || a.nodes()[i].type != b.nodes()[i].type)
      throw EvalError(
          fmt::format("parameter_distance: node {} differs ('{}' vs '{}')", i, a.nodes()[i].id, b.nodes()[i].id));
  const ParameterSet pb = parameters_of(b, true, false, reg);
  double sum = 0.0;
  std::int64_t count = 0;
  const ParameterSet va = sa.values();
  for (std::size_t i = 0; i < sa.keys().size(); ++i) {
    const std::string& k = sa.keys()[i];
    const at::Tensor x = va.values.at(k).detach(), y = pb.values.at(k);
    if (x.sizes() != y.sizes()) throw EvalError(fmt::format("parameter_distance: '{}' has different lengths", k));
    at::Tensor span = sa.span(i);
    sum += ((x - y).abs() / span.clamp_min(1e-12)).masked_fill(span <= 0, 0.0).sum().item<double>();
    count += (span > 0).sum().item<std::int64_t>();
  }
  return count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace matgraph
