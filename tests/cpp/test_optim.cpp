// Optimisation: parameter recovery on bundled graphs, stopping rules, the discrete search, and errors.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "support.hpp"

using namespace matgraph;

namespace {

at::Tensor target_of(const Graph& g, int res) { return render(evaluate(g, EvalOptions{res}))[0]; }

// Each continuous parameter's error in the normalised space, weighted by how much the loss at the
// truth rises when that parameter alone moves (parameters the image ignores weigh nothing).
double weighted_error(const Graph& truth, const Graph& guess, int res) {
  auto lt = make_loss("default")->against(target_of(truth, res));
  const ParameterSet t = parameters_of(truth, true), x = parameters_of(guess, true);
  double num = 0, den = 0;
  for (const auto& [k, v] : t.values) {
    const auto slash = k.find('/');
    const ParamDef* d = Registry::global().at(truth.find(k.substr(0, slash))->type).find_param(k.substr(slash + 1));
    const double span = d->max - d->min;
    if (span <= 0) continue;
    ParameterSet probe;
    probe.values[k] = (v + 0.05 * span).clamp(d->min, d->max);
    if (at::equal(probe.values[k], v)) probe.values[k] = (v - 0.05 * span).clamp(d->min, d->max);
    at::NoGradGuard ng;
    const double s = lt->distance(render(Evaluator(truth).evaluate(EvalOptions{res}, probe))).item<double>();
    num += s * ((x.values.at(k) - v).abs() / span).mean().item<double>();
    den += s;
  }
  return den > 0 ? num / den : 0.0;
}

}  // namespace

TEST_CASE("optimisation recovers perturbed parameters of bundled graphs", "[optim]") {
  // wood and rusted_metal recover tenfold (the median over five perturbations, so that one unlucky start does
  // not decide); the sharp-edged tile patterns (bricks, tiles) and marble's warps have loss landscapes with many
  // local minima at 64 px (docs/optimization.md): they must improve.
  for (const std::string name : {"wood", "rusted_metal", "bricks", "marble"}) {
    const bool smooth = name == "wood" || name == "rusted_metal";
    INFO(name);
    const Graph truth = mgtest::example(name);
    std::vector<double> ratios;
    for (std::int64_t seed = smooth ? 1 : 5; seed <= 5; ++seed) {
      INFO("perturbation seed " << seed);
      const Graph start = perturb_parameters(truth, 0.1, seed);
      OptimizeOptions o;
      o.resolution = 64;
      o.steps = 200;
      o.patience = 0;
      o.learning_rate = 0.004;
      OptimizeResult r = optimize(start, target_of(truth, 64), o);
      CHECK(r.steps == 200);
      CHECK(r.losses.size() == 200);
      CHECK(r.initial_loss == Approx(r.losses.front()));
      CHECK(r.initial_loss >= 2.0 * r.best_loss);
      ratios.push_back(r.initial_loss / r.best_loss);
      if (smooth)
        CHECK(weighted_error(truth, r.graph, 64) < weighted_error(truth, start, 64));  // back towards the truth
      CHECK(!r.parameters.empty());
      validate(r.graph);
    }
    std::sort(ratios.begin(), ratios.end());
    INFO("median loss ratio " << ratios[ratios.size() / 2]);
    if (smooth) CHECK(ratios[ratios.size() / 2] >= 10.0);  // the loss falls tenfold
  }
}

TEST_CASE("optimisation keeps frozen parameters and stays inside every range", "[optim]") {
  const Graph truth = mgtest::example("marble");
  const Graph start = perturb_parameters(truth, 0.2, 1);
  OptimizeOptions o;
  o.resolution = 32;
  o.steps = 20;
  o.learning_rate = 0.2;  // large steps push parameters against their bounds
  const ParameterSet before = parameters_of(start, true);
  o.frozen = {before.values.begin()->first};
  OptimizeResult r = optimize(start, target_of(truth, 32), o);
  const ParameterSet after = parameters_of(r.graph, true);
  CHECK(at::equal(after.values.at(o.frozen[0]), before.values.at(o.frozen[0])));
  CHECK(std::find(r.parameters.begin(), r.parameters.end(), o.frozen[0]) == r.parameters.end());
  for (const auto& n : r.graph.nodes()) {
    const NodeType& t = Registry::global().at(n.type);
    for (const auto& d : t.params) {
      if (!d.continuous() || !n.params.count(d.name)) continue;
      const auto& v = n.params.at(d.name).values;
      for (std::size_t i = 0; i < v.size(); ++i) {
        INFO(n.id << "/" << d.name);
        const int c = static_cast<int>(i % std::max(1, d.width));
        CHECK(v[i] >= d.column_min(c) - 1e-6);
        CHECK(v[i] <= d.column_max(c) + 1e-6);
      }
    }
  }
}

TEST_CASE("optimisation stops early on a plateau and when the callback says so", "[optim]") {
  const Graph g = mgtest::example("wood");
  OptimizeOptions o;
  o.resolution = 32;
  o.steps = 200;
  o.patience = 10;
  OptimizeResult r = optimize(g, target_of(g, 32), o);  // already at the optimum
  CHECK(r.early_stopped);
  CHECK(r.steps < 200);
  CHECK(r.best_loss <= r.initial_loss);

  int calls = 0;
  o.patience = 0;
  o.progress = [&](const OptimizeProgress& p) {
    ++calls;
    CHECK(p.step == calls);
    CHECK(p.steps == 200);
    CHECK(p.best_loss <= p.loss + 1e-12);
    return calls < 5;
  };
  r = optimize(perturb_parameters(g, 0.1), target_of(g, 32), o);
  CHECK(r.cancelled);
  CHECK(r.steps == 5);
  CHECK(calls == 5);
}

TEST_CASE("the discrete search finds a tiling count that gradients cannot", "[optim]") {
  const Graph truth = mgtest::example("tiles");
  Graph start = truth;
  const ParamDef& nbx = *Registry::global().at("tile_generator").find_param("Nb_X");
  start.find("tiles")->params["Nb_X"] = ParamValue{nbx.type, {5}};
  OptimizeOptions o;
  o.resolution = 64;
  o.steps = 4;
  o.search_rounds = 1;
  o.search_parameters = {"tiles/Nb_X"};
  OptimizeResult r = optimize(start, target_of(truth, 64), o);
  REQUIRE(r.search_log.size() == 1);
  CHECK_THAT(r.search_log[0], Catch::Contains("tiles/Nb_X: 5 -> 6"));
  CHECK(r.graph.find("tiles")->params.at("Nb_X").values.at(0) == 6);
  CHECK(r.best_loss < 0.5 * r.initial_loss);

  // By default the search considers seeds and count-like integers of every node.
  o.search_parameters.clear();
  o.steps = 2;
  r = optimize(start, target_of(truth, 64), o);
  CHECK(r.best_loss <= r.initial_loss);
  o.search_parameters = {"tiles/Interstice"};
  CHECK_THROWS_AS(optimize(start, target_of(truth, 64), o), EvalError);  // continuous: not searchable
  o.search_parameters = {"nowhere/randomseed"};
  CHECK_THROWS_AS(optimize(start, target_of(truth, 64), o), EvalError);
}

TEST_CASE("optimisation rejects bad options, targets and graphs", "[optim]") {
  const Graph g = mgtest::example("tiles");
  const at::Tensor t = target_of(g, 32);
  OptimizeOptions o;
  o.resolution = 32;
  o.steps = -1;
  CHECK_THROWS_AS(optimize(g, t, o), EvalError);
  o.steps = 2;
  o.learning_rate = 0;
  CHECK_THROWS_AS(optimize(g, t, o), EvalError);
  o.learning_rate = 0.01;
  o.resolution = 100;
  CHECK_THROWS_AS(optimize(g, t, o), EvalError);
  o.resolution = 32;
  o.loss = "vgg";
  CHECK_THROWS_AS(optimize(g, t, o), ModelError);
  o.loss = "nope";
  CHECK_THROWS_AS(optimize(g, t, o), Error);
  o.loss = "default";
  CHECK_THROWS_AS(optimize(g, at::rand({2, 32, 32}), o), EvalError);
  CHECK_THROWS_AS(optimize(g, at::full({3, 32, 32}, NAN), o), EvalError);
  CHECK_THROWS_AS(optimize(g, at::rand({3, 8, 8}), o), EvalError);
  Graph bad = g;
  bad.add_node("dangling", "blend");
  CHECK_THROWS_AS(optimize(bad, t, o), ValidationError);
  o.steps = 0;  // zero steps: the input graph and its loss
  OptimizeResult r = optimize(g, t, o);
  CHECK(r.steps == 0);
  CHECK(r.best_loss == Approx(r.initial_loss));
}

TEST_CASE("targets are centre-cropped squares at the optimisation resolution", "[optim]") {
  at::Tensor wide = at::zeros({3, 40, 80});
  wide.narrow(2, 20, 40).fill_(1.0);  // the centre square is white, the sides black
  at::Tensor t = prepare_target(wide, 32);
  CHECK(t.sizes() == at::IntArrayRef({1, 3, 32, 32}));
  CHECK(t.min().item<double>() == Approx(1.0));
  CHECK(prepare_target(at::rand({1, 1, 20, 20}), 64).sizes() == at::IntArrayRef({1, 3, 64, 64}));
  CHECK(prepare_target(at::rand({4, 64, 64}) * 3, 16).max().item<double>() <= 1.0);
}

TEST_CASE("perturbation is deterministic, bounded and measured in the normalised space", "[optim]") {
  const Graph g = mgtest::example("bricks");
  CHECK(parameter_distance(g, g) == Approx(0.0).margin(1e-6));
  CHECK(parameter_distance(perturb_parameters(g, 0.0, 3), g) == Approx(0.0).margin(1e-6));
  const Graph a = perturb_parameters(g, 0.1, 3), b = perturb_parameters(g, 0.1, 3), c = perturb_parameters(g, 0.1, 4);
  CHECK(a.to_json() == b.to_json());
  CHECK(a.to_json() != c.to_json());
  const double d = parameter_distance(a, g);
  CHECK(d > 0.005);
  CHECK(d <= 0.1 + 1e-6);
  CHECK(parameter_distance(perturb_parameters(g, 0.3, 3), g) > d);
  CHECK_THROWS_AS(perturb_parameters(g, 1.5), EvalError);
  CHECK_THROWS_AS(parameter_distance(g, mgtest::example("wood")), EvalError);
}
