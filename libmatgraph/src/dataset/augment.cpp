// Parameter statistics across a dataset and the seed's parameter augmentation.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "dataset/internal.hpp"

namespace matgraph {
namespace {

std::string stat_key(const std::string& type, const std::string& param, int element) {
  return fmt::format("{}/{}/{}", type, param, element);
}

bool augmentable(const ParamDef& d) { return d.name != "randomseed" && (d.continuous() || d.type == ParamType::Int); }

}  // namespace

void ParamStatistics::add(const Graph& g, const Registry& reg) {
  for (const Node& n : g.nodes()) {
    const NodeType* t = reg.find(n.type);
    if (!t) continue;
    for (const ParamDef& d : t->params) {
      if (!augmentable(d)) continue;
      const ParamValue v = n.param(*t, d.name);
      const int width = std::max(d.width, 1);
      for (std::size_t i = 0; i < v.values.size(); ++i) {
        Acc& a = acc_[stat_key(t->name, d.name, static_cast<int>(i % static_cast<std::size_t>(width)))];
        a.n += 1;
        a.sum += v.values[i];
        a.sum2 += v.values[i] * v.values[i];
      }
    }
  }
}

std::optional<ParamStatistics::Entry> ParamStatistics::find(const std::string& type, const std::string& param,
                                                            int element) const {
  auto it = acc_.find(stat_key(type, param, element));
  if (it == acc_.end() || it->second.n == 0) return std::nullopt;
  const Acc& a = it->second;
  Entry e;
  e.count = a.n;
  e.mean = a.sum / static_cast<double>(a.n);
  e.std = a.n > 1 ? std::sqrt(std::max(0.0, (a.sum2 - a.sum * e.mean) / static_cast<double>(a.n - 1))) : 0.0;
  return e;
}

std::string ParamStatistics::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, a] : acc_) {
    const std::size_t s1 = k.find('/'), s2 = k.find('/', s1 + 1);
    auto e = find(k.substr(0, s1), k.substr(s1 + 1, s2 - s1 - 1), std::stoi(k.substr(s2 + 1)));
    j[k] = {e->count, e->mean, e->std};
  }
  return j.dump();
}

ParamStatistics ParamStatistics::from_json(const std::string& text) {
  ParamStatistics s;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw ParseError(fmt::format("parameter statistics: {}", e.what()));
  }
  if (!j.is_object()) throw ParseError("parameter statistics: expected a JSON object");
  for (const auto& [k, v] : j.items()) {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number_integer() || !v[1].is_number() || !v[2].is_number() ||
        std::count(k.begin(), k.end(), '/') != 2)
      throw ParseError(
          fmt::format("parameter statistics: entry '{}' is not \"type/param/element\": [count, mean, std]", k));
    Acc a;
    a.n = v[0].get<std::int64_t>();
    const double mean = v[1].get<double>(), sd = v[2].get<double>();
    a.sum = mean * static_cast<double>(a.n);
    // Inverse of find(): sum2 such that the unbiased variance comes back as sd^2.
    a.sum2 = sd * sd * static_cast<double>(std::max<std::int64_t>(a.n - 1, 0)) + a.sum * mean;
    s.acc_[k] = a;
  }
  return s;
}

Graph augment(const Graph& g, const ParamStatistics& stats, const AugmentOptions& opts, std::uint64_t seed,
              const Registry& reg) {
  Graph out = g;
  dataset_detail::Rng rng(dataset_detail::mix(seed, 0xA5A5F00Dull));
  for (Node& n : out.nodes()) {
    const NodeType* t = reg.find(n.type);
    if (!t) continue;
    for (const ParamDef& d : t->params) {
      if (!augmentable(d)) continue;
      ParamValue v = n.param(*t, d.name);
      if (v.values.empty()) continue;
      const bool is_int = d.type == ParamType::Int;
      const double alpha = is_int ? opts.alpha_int : opts.alpha_float, beta = is_int ? opts.beta_int : opts.beta_float;
      const int width = std::max(d.width, 1);
      bool changed = false;
      for (std::size_t i = 0; i < v.values.size(); ++i) {
        const int col = static_cast<int>(i % static_cast<std::size_t>(width));
        const double x = v.values[i];
        auto e = stats.find(t->name, d.name, col);
        double y;
        if (e && e->count >= opts.min_count && e->std > 0.0) y = x + beta * e->std * rng.normal();
        else y = x * (1.0 + alpha * (2.0 * rng.uniform() - 1.0));
        const double lo = d.min_per_column.empty() ? d.min : d.column_min(col);
        const double hi = d.max_per_column.empty() ? d.max : d.column_max(col);
        y = std::clamp(y, lo, hi);
        if (is_int) y = std::round(y);
        changed = changed || y != x;
        v.values[i] = y;
      }
      if (changed) n.params[d.name] = v;
    }
  }
  return out;
}

Graph offset_seeds(const Graph& g, std::int64_t offset, const Registry& reg) {
  Graph out = g;
  if (offset == 0) return out;
  for (Node& n : out.nodes()) {
    const NodeType* t = reg.find(n.type);
    const ParamDef* d = t ? t->find_param("randomseed") : nullptr;
    if (!d || d->type != ParamType::Int) continue;
    ParamValue v = n.param(*t, d->name);
    const double span = d->max - d->min + 1.0;
    for (double& x : v.values)
      x = d->min + std::fmod(std::fmod(x - d->min + static_cast<double>(offset), span) + span, span);
    n.params[d->name] = v;
  }
  return out;
}

}  // namespace matgraph
