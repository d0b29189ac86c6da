// The optimisation loop: evaluate -> render -> loss -> backward -> Adam in the normalised space,
// with early stopping, a cosine learning-rate schedule and discrete search rounds between phases.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "core/adam.hpp"
#include "matgraph/optim.hpp"
#include "optim/param_space.hpp"
#include "optim/search.hpp"

namespace matgraph {

using optim_detail::ParamSpace;
using optim_detail::SearchParam;

at::Tensor prepare_target(const at::Tensor& image, int resolution) {
  if (!image.defined()) throw EvalError("target: undefined image");
  at::Tensor x = image.detach();
  if (x.dim() == 4) {
    if (x.size(0) != 1) throw EvalError(fmt::format("target: expected one image, got a batch of {}", x.size(0)));
    x = x[0];
  }
  if (x.dim() != 3) throw EvalError(fmt::format("target: expected C x H x W, got {} dimensions", image.dim()));
  if (x.size(0) == 1) x = x.expand({3, x.size(1), x.size(2)});
  else if (x.size(0) == 4) x = x.narrow(0, 0, 3);
  else if (x.size(0) != 3) throw EvalError(fmt::format("target: expected 1, 3 or 4 channels, got {}", x.size(0)));
  if (x.size(1) < 16 || x.size(2) < 16)
    throw EvalError(fmt::format("target: {} x {} pixels is too small (16 at least)", x.size(2), x.size(1)));
  x = x.to(at::kFloat);
  if (!at::isfinite(x).all().item<bool>()) throw EvalError("target: the image has NaN or infinite values");
  x = x.clamp(0.0, 1.0);
  const std::int64_t H = x.size(1), W = x.size(2), s = std::min(H, W);
  x = x.narrow(1, (H - s) / 2, s).narrow(2, (W - s) / 2, s).unsqueeze(0).contiguous();
  if (s > resolution) return at::adaptive_avg_pool2d(x, {resolution, resolution});
  if (s < resolution) return at::upsample_bilinear2d(x, {resolution, resolution}, false);
  return x;
}

namespace {

struct Best {
  double loss = std::numeric_limits<double>::infinity();
  int step = 0;
  std::vector<at::Tensor> u;
  ParameterSet discrete;
};

ParameterSet merged(const ParameterSet& a, const ParameterSet& b) {
  ParameterSet p = a;
  for (const auto& [k, v] : b.values) p.values[k] = v;
  return p;
}

void check(const OptimizeOptions& o) {
  if (o.steps < 0) throw EvalError(fmt::format("optimize: steps must be >= 0, got {}", o.steps));
  if (!(o.learning_rate > 0) || !std::isfinite(o.learning_rate))
    throw EvalError(fmt::format("optimize: learning rate must be positive, got {}", o.learning_rate));
  if (o.patience < 0) throw EvalError("optimize: patience must be >= 0");
  if (o.search_rounds < 0 || o.search_rounds > 100) throw EvalError("optimize: search rounds must be 0..100");
  if (o.search_candidates < 1 || o.search_candidates > 64) throw EvalError("optimize: search candidates must be 1..64");
  if (!(o.min_improvement >= 0)) throw EvalError("optimize: min_improvement must be >= 0");
}

// One optimisation run: its state, and the steps optimize() takes in order.
class Fit {
 public:
  Fit(const Graph& graph, const at::Tensor& target_image, const OptimizeOptions& o, const Registry& reg)
      : graph_(graph),
        o_(o),
        reg_(reg),
        ev_(graph, reg),
        target_(prepare_target(target_image, o.resolution)),
        loss_(make_loss(o.loss, loss_options(o))),
        lt_(loss_->against(target_)),
        space_(graph, o.frozen, reg),
        adam_(space_.leaves(), {0.9, 0.999, 1e-8, /*finite_grads=*/true}),
        rng_(static_cast<std::uint64_t>(o.seed) * 6364136223846793005ULL + 1442695040888963407ULL) {
    eo_.resolution = o.resolution;
    eo_.seed = o.graph_seed;
    // At 256 px and below ATen's per-operation threads cost more than they save in the render, the
    // loss and the backward (docs/performance.md): steps run on one intra-op thread and give the
    // library's threads to the forward's independent branches instead.
    if (o.resolution <= 256) {
      eo_.node_threads = num_threads();
      step_threads_ = 1;
    }
    if (o.search_rounds > 0) searchable_ = optim_detail::search_parameters(graph, o.search_parameters, reg);
    all_ = parameters_of(graph, false, false, reg);
    res_.parameters = space_.keys();
  }

  OptimizeResult run() {
    const int phases = o_.search_rounds + 1;
    for (int phase = 0; phase < phases && !stop_; ++phase) {
      if (phase > 0) search_round(phase);
      gradient_phase(phase, phases);
    }
    return finish();
  }

 private:
  static LossOptions loss_options(const OptimizeOptions& o) {
    LossOptions lo = o.loss_options;
    if (lo.seed == 0) lo.seed = o.seed;
    return lo;
  }

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

  std::int64_t current_int(const std::string& key) const {
    auto it = discrete_.values.find(key);
    const at::Tensor& t = it != discrete_.values.end() ? it->second : all_.values.at(key);
    return t.reshape({-1})[0].item<std::int64_t>();
  }

  void remember_best(double loss) {
    best_.loss = loss;
    best_.u = space_.snapshot();
    best_.discrete = discrete_;
  }

  // One search round: for each searchable parameter (in random order), evaluate the current point and
  // every candidate as one batch (same loss draw for all) and keep the best.
  void search_round(int round) {
    std::vector<SearchParam> order = searchable_;
    std::shuffle(order.begin(), order.end(), rng_);
    at::NoGradGuard ng;
    for (const auto& sp : order) {
      const std::int64_t cur = current_int(sp.key);
      std::vector<std::int64_t> cand = optim_detail::candidates(sp, cur, o_.search_candidates, rng_);
      if (cand.empty()) continue;
      cand.insert(cand.begin(), cur);
      const auto B = static_cast<std::int64_t>(cand.size());
      ParameterSet p = merged(space_.values(), discrete_);
      for (auto& [k, v] : p.values) v = v.detach().expand({B, v.size(1)}).contiguous();
      p.values[sp.key] = at::tensor(cand, at::kLong).view({B, 1});
      at::Tensor l = lt_->distance(render(ev_.evaluate(eo_, p), o_.render));
      const auto li = l.argmin().item<std::int64_t>();
      const double lc = l[0].item<double>(), lb = l[li].item<double>();
      if (li > 0 && std::isfinite(lb) && lb < lc * (1.0 - 1e-3)) {
        discrete_.values[sp.key] = at::tensor(std::vector<std::int64_t>{cand[li]}, at::kLong).view({1, 1});
        res_.search_log.push_back(
            fmt::format("round {}: {}: {} -> {} (loss {:.5g} -> {:.5g})", round, sp.key, cur, cand[li], lc, lb));
        if (lb < best_.loss) remember_best(lb);
      }
    }
  }

  // The gradient steps of one phase, until its share of the steps, a plateau or a cancel.
  void gradient_phase(int phase, int phases) {
    const int phase_end = static_cast<int>(static_cast<std::int64_t>(o_.steps) * (phase + 1) / phases);
    double ema = std::numeric_limits<double>::quiet_NaN(), best_ema = std::numeric_limits<double>::infinity();
    int last_improve = step_;
    for (; step_ < phase_end; ++step_) {
      const double lr =
          lr_factor_ * o_.learning_rate * (0.1 + 0.45 * (1.0 + std::cos(M_PI * step_ / std::max(1, o_.steps))));
      const double lv = gradient_step(lr);
      ema = std::isnan(ema) ? lv : 0.9 * ema + 0.1 * lv;
      if (ema < best_ema * (1.0 - o_.min_improvement)) {
        best_ema = ema;
        last_improve = step_;
      }
      if (o_.progress) {
        OptimizeProgress pr{step_ + 1, o_.steps, lv, best_.loss, lr, elapsed()};
        if (!o_.progress(pr)) {
          res_.cancelled = stop_ = true;
          ++step_;
          break;
        }
      }
      if (o_.patience > 0 && step_ - last_improve >= o_.patience) {
        ++step_;
        if (phase + 1 == phases) res_.early_stopped = stop_ = true;
        break;
      }
    }
  }

  // Evaluates the current point, then takes an Adam step from it (or, when the loss diverges,
  // goes back to the best point with half the learning rate); returns the loss.
  double gradient_step(double lr) {
    ScopedNumThreads threads(step_threads_);  // 0: as the caller set them
    at::Tensor l = lt_->distance(render(ev_.evaluate(eo_, merged(space_.values(), discrete_)), o_.render)).mean();
    const double lv = l.item<double>();
    if (!std::isfinite(lv)) throw EvalError(fmt::format("optimize: the loss became {} at step {}", lv, step_));
    if (step_ == 0) res_.initial_loss = lv;
    res_.losses.push_back(lv);
    if (lv < best_.loss) {
      remember_best(lv);
      best_.step = step_;
    }
    if (space_.leaves().empty()) return lv;
    if (lv > 2.0 * best_.loss && halvings_ < 8 && !best_.u.empty()) {
      space_.restore(best_.u);
      discrete_ = best_.discrete;
      lr_factor_ *= 0.5;
      ++halvings_;
    } else {
      l.backward();
      adam_.step(lr, 0.0, {}, scales_);
      for (at::Tensor& u : space_.leaves())
        if (u.grad().defined()) u.mutable_grad().zero_();
      space_.project();
    }
    return lv;
  }

  OptimizeResult finish() {
    res_.steps = step_;
    if (o_.steps == 0) {
      at::NoGradGuard ng;
      res_.initial_loss = best_.loss = lt_->distance(render(ev_.evaluate(eo_), o_.render)).mean().item<double>();
    }
    if (!best_.u.empty()) space_.restore(best_.u);
    res_.best_loss = best_.loss;
    res_.best_step = best_.step;
    res_.graph = graph_;
    apply_parameters(res_.graph, space_.values(), 0, reg_);
    apply_parameters(res_.graph, best_.discrete, 0, reg_);
    res_.seconds = elapsed();
    logger()->debug("optimize: {} steps, loss {:.5g} -> {:.5g} in {:.1f} s", res_.steps, res_.initial_loss,
                    res_.best_loss, res_.seconds);
    return std::move(res_);
  }

  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  const Graph& graph_;
  const OptimizeOptions& o_;
  const Registry& reg_;
  Evaluator ev_;  // validates
  EvalOptions eo_;
  at::Tensor target_;
  std::unique_ptr<Loss> loss_;
  std::unique_ptr<LossTarget> lt_;
  ParamSpace space_;
  core_detail::Adam adam_;
  const std::vector<at::Tensor> scales_ = space_.step_scales();
  std::vector<SearchParam> searchable_;
  ParameterSet all_;
  ParameterSet discrete_;  // accepted discrete changes
  std::mt19937_64 rng_;
  OptimizeResult res_;
  Best best_;
  bool stop_ = false;
  int step_ = 0;
  double lr_factor_ = 1.0;  // halved whenever the loss diverges (and the best point is restored)
  int halvings_ = 0;
  int step_threads_ = 0;
};

}  // namespace

OptimizeResult optimize(const Graph& graph, const at::Tensor& target_image, const OptimizeOptions& o,
                        const Registry& reg) {
  check(o);
  ensure_runtime();
  return Fit(graph, target_image, o, reg).run();
}

}  // namespace matgraph
