// Reading a dataset folder: the manifest, then parts on demand (a small cache of recent ones).
#include <ATen/ATen.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "dataset/internal.hpp"
#include "matgraph/io.hpp"

namespace matgraph {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace dataset_detail;

namespace {
std::vector<std::string> captions_of_line(const json& line) {
  std::vector<std::string> out;
  if (line.contains("captions") && line["captions"].is_array())
    for (const auto& c : line["captions"])
      if (c.is_string()) out.push_back(c.get<std::string>());
  if (out.empty() && line.contains("caption") && line["caption"].is_string())
    out.push_back(line["caption"].get<std::string>());
  return out;
}
}  // namespace

struct Dataset::Impl {
  fs::path dir;
  std::string split, manifest_text;
  json manifest;
  struct UnitRef {
    std::string file, base_id;
    std::int64_t train = 0, val = 0, first = 0, count = 0;  // first: index of the unit's first sample in the split
  };
  std::vector<UnitRef> units;
  std::int64_t total = 0;
  struct Loaded {
    std::vector<std::string> lines;
    at::Tensor condition, image;
  };
  mutable std::mutex mu;
  mutable std::deque<std::pair<std::size_t, std::shared_ptr<Loaded>>> cache;

  std::shared_ptr<Loaded> load(std::size_t u) const {
    {
      std::lock_guard<std::mutex> lock(mu);
      for (auto& [k, v] : cache)
        if (k == u) return v;
    }
    auto l = std::make_shared<Loaded>();
    const UnitRef& r = units[u];
    std::istringstream in(read_text((dir / (r.file + ".jsonl")).string()));
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) l->lines.push_back(std::move(line));
    const std::int64_t n = r.train + r.val;
    if (static_cast<std::int64_t>(l->lines.size()) != n)
      throw ParseError(fmt::format("dataset part '{}': {} samples, the manifest says {}", r.file, l->lines.size(), n));
    if (n > 0) {
      SafeTensors st = read_safetensors((dir / (r.file + ".safetensors")).string());
      auto c = st.tensors.find("condition"), im = st.tensors.find("image");
      if (c == st.tensors.end() || im == st.tensors.end() || c->second.size(0) != n || im->second.size(0) != n)
        throw ParseError(
            fmt::format("dataset part '{}': tensors 'condition' and 'image' with {} rows expected", r.file, n));
      l->condition = c->second;
      l->image = im->second;
    }
    std::lock_guard<std::mutex> lock(mu);
    cache.emplace_back(u, l);
    if (cache.size() > 8) cache.pop_front();
    return l;
  }
  std::int64_t row_of(const UnitRef& r, std::int64_t offset) const {
    return split == "val" ? r.train + offset : offset;
  }
  // Calls f with the parsed line of every sample of the split, in order.
  template <class F>
  void each_line(F&& f) const {
    for (std::size_t u = 0; u < units.size(); ++u) {
      const auto& r = units[u];
      if (r.count == 0) continue;
      auto l = load(u);
      for (std::int64_t k = 0; k < r.count; ++k) {
        const std::int64_t row = row_of(r, k);
        json line;
        try {
          line = json::parse(l->lines[static_cast<std::size_t>(row)]);
        } catch (const std::exception& e) {
          throw ParseError(fmt::format("dataset part '{}' line {}: {}", r.file, row + 1, e.what()));
        }
        f(line);
      }
    }
  }
};

Dataset::Dataset(const std::string& dir, const std::string& split) : impl_(std::make_unique<Impl>()) {
  if (split != "train" && split != "val" && split != "all")
    throw Error(fmt::format("dataset: unknown split '{}' (train, val or all)", split));
  impl_->dir = dir;
  impl_->split = split;
  const std::string path = (fs::path(dir) / kManifest).string();
  if (!fs::exists(path))
    throw IoError(
        fmt::format("'{}' is not a dataset folder (no {}; an unfinished or sharded build has none until it is "
                    "finished or merged)",
                    dir, kManifest));
  impl_->manifest_text = read_text(path);
  try {
    impl_->manifest = json::parse(impl_->manifest_text);
  } catch (const std::exception& e) {
    throw ParseError(fmt::format("'{}': {}", path, e.what()));
  }
  const json& m = impl_->manifest;
  if (!m.is_object() || m.value("format", "") != "matgraph.dataset")
    throw ParseError(fmt::format("'{}' is not a matgraph dataset manifest", path));
  if (!m.contains("version") || !m["version"].is_number_integer() || m["version"].get<int>() > kDatasetFormatVersion)
    throw ParseError(fmt::format("'{}': dataset format version {} is newer than this library reads ({})", path,
                                 m.contains("version") ? m["version"].dump() : "?", kDatasetFormatVersion));
  try {
    for (const auto& u : m.at("units")) {
      Impl::UnitRef r;
      r.file = u.at("file").get<std::string>();
      r.base_id = u.at("base_id").get<std::string>();
      r.train = u.at("train").get<std::int64_t>();
      r.val = u.at("val").get<std::int64_t>();
      r.count = split == "train" ? r.train : split == "val" ? r.val : r.train + r.val;
      r.first = impl_->total;
      impl_->total += r.count;
      impl_->units.push_back(std::move(r));
    }
  } catch (const json::exception& e) {
    throw ParseError(fmt::format("'{}': malformed unit list: {}", path, e.what()));
  }
}

Dataset::~Dataset() = default;
Dataset::Dataset(Dataset&&) noexcept = default;
Dataset& Dataset::operator=(Dataset&&) noexcept = default;

std::int64_t Dataset::size() const { return impl_->total; }
const std::string& Dataset::manifest_json() const { return impl_->manifest_text; }

DatasetSample Dataset::at(std::int64_t i) const {
  if (i < 0 || i >= impl_->total)
    throw Error(fmt::format("dataset: sample {} out of range (the {} split has {})", i, impl_->split, impl_->total));
  auto it = std::upper_bound(impl_->units.begin(), impl_->units.end(), i,
                             [](std::int64_t v, const Impl::UnitRef& r) { return v < r.first; });
  --it;
  while (it->count == 0) ++it;  // (empty units share their first index with the next)
  const std::size_t u = static_cast<std::size_t>(it - impl_->units.begin());
  auto l = impl_->load(u);
  const std::int64_t row = impl_->row_of(*it, i - it->first);
  json line;
  try {
    line = json::parse(l->lines[static_cast<std::size_t>(row)]);
  } catch (const std::exception& e) {
    throw ParseError(fmt::format("dataset part '{}' line {}: {}", it->file, row + 1, e.what()));
  }
  DatasetSample s;
  s.id = line.value("id", "");
  s.base_id = line.value("base_id", "");
  s.topology_id = line.value("topology_id", "");
  s.split = line.value("split", "");
  s.caption = line.value("caption", "");
  s.captions = captions_of_line(line);
  s.variant = line.value("variant", "");
  s.variation = line.value("variation", 0);
  s.graph = Graph::from_json(line.at("graph").dump());
  s.condition = l->condition[row].to(at::kFloat);
  s.image = l->image[row].to(at::kFloat) / 255.0;
  return s;
}

at::Tensor Dataset::conditions() const {
  std::vector<at::Tensor> rows;
  for (std::size_t u = 0; u < impl_->units.size(); ++u) {
    const auto& r = impl_->units[u];
    if (r.count == 0) continue;
    auto l = impl_->load(u);
    rows.push_back(l->condition.narrow(0, impl_->row_of(r, 0), r.count).to(at::kFloat));
  }
  if (rows.empty()) return at::zeros({0, 0}, at::kFloat);
  return at::cat(rows, 0);
}

std::vector<std::string> Dataset::base_ids() const {
  std::vector<std::string> out;
  for (const auto& r : impl_->units) out.insert(out.end(), static_cast<std::size_t>(r.count), r.base_id);
  return out;
}

at::Tensor Dataset::images() const {
  std::vector<at::Tensor> rows;
  for (std::size_t u = 0; u < impl_->units.size(); ++u) {
    const auto& r = impl_->units[u];
    if (r.count == 0) continue;
    auto l = impl_->load(u);
    rows.push_back(l->image.narrow(0, impl_->row_of(r, 0), r.count));
  }
  if (rows.empty()) return at::zeros({0, 3, 0, 0}, at::kByte);
  return at::cat(rows, 0);
}

std::vector<std::vector<std::string>> Dataset::captions() const {
  std::vector<std::vector<std::string>> out;
  impl_->each_line([&](const json& line) { out.push_back(captions_of_line(line)); });
  return out;
}

std::vector<std::string> Dataset::topology_ids() const {
  std::vector<std::string> out;
  impl_->each_line([&](const json& line) { out.push_back(line.value("topology_id", "")); });
  return out;
}

at::Tensor Dataset::embeddings(const Encoder& encoder) const {
  const std::string hash = encoder.weights_hash().empty() ? std::string("fixed") : encoder.weights_hash();
  const fs::path file =
      impl_->dir / "embeddings" / fmt::format("{}-{}-{}.safetensors", encoder.name(), hash, impl_->split);
  std::error_code ec;
  if (fs::exists(file, ec)) {
    try {
      SafeTensors st = read_safetensors(file.string());
      auto it = st.tensors.find("embeddings");
      if (it != st.tensors.end() && it->second.dim() == 2 && it->second.size(0) == impl_->total &&
          it->second.size(1) == encoder.dim())
        return it->second.to(at::kFloat);
    } catch (const Error& e) {
      logger()->warn("dataset: recomputing the embeddings cache '{}' ({})", file.string(), e.what());
    }
  }
  at::Tensor imgs = images();
  std::vector<at::Tensor> rows;
  for (std::int64_t s = 0; s < imgs.size(0); s += 64) {
    const std::int64_t n = std::min<std::int64_t>(64, imgs.size(0) - s);
    rows.push_back(encoder.encode(imgs.narrow(0, s, n).to(at::kFloat) / 255.0));
  }
  at::Tensor out = rows.empty() ? at::zeros({0, encoder.dim()}, at::kFloat) : at::cat(rows, 0).contiguous();
  try {
    fs::create_directories(file.parent_path());
    write_safetensors(file.string(), {{"embeddings", out}},
                      {{"encoder", encoder.name()}, {"weights_hash", encoder.weights_hash()}, {"split", impl_->split}});
  } catch (const std::exception& e) {
    logger()->warn("dataset: could not keep the embeddings in '{}' ({})", file.string(), e.what());
  }
  return out;
}

}  // namespace matgraph
