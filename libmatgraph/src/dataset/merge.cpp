// Merging the shard folders of one build into one dataset.
#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "dataset/internal.hpp"

namespace matgraph {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace dataset_detail;

DatasetCounts merge_datasets(const std::vector<std::string>& shards, const std::string& out) {
  if (shards.empty()) throw Error("dataset merge: no shard folders given");
  const fs::path dst(out);
  if (fs::exists(dst / kManifest) || fs::exists(dst / kBuildFile))
    throw Error(fmt::format("dataset merge: '{}' already holds a dataset; merge into a new folder", out));
  json first;
  std::set<std::int64_t> seen_shards;
  std::map<std::int64_t, json> parts;
  std::map<std::int64_t, fs::path> part_dir;
  for (const auto& s : shards) {
    const fs::path dir(s);
    std::error_code same_ec;
    if (fs::equivalent(dir, dst, same_ec))
      throw Error(fmt::format("dataset merge: the output '{}' is one of the shards", out));
    json b = read_json((dir / kBuildFile).string());
    if (first.is_null()) first = b;
    if (b.value("settings_hash", "") != first.value("settings_hash", "")) {
      std::string what = "the sources' contents";
      for (const auto& [k, v] : first["settings"].items())
        if (!b["settings"].contains(k) || b["settings"][k] != v) {
          what = "setting '" + k + "'";
          break;
        }
      throw Error(fmt::format("dataset merge: '{}' was built with other settings than '{}' ({} differs)", s,
                              shards.front(), what));
    }
    const std::int64_t n = b["shard"]["count"].get<std::int64_t>(), i = b["shard"]["index"].get<std::int64_t>();
    if (n != first["shard"]["count"].get<std::int64_t>())
      throw Error(fmt::format("dataset merge: '{}' is shard {}/{}, the others are of {}", s, i, n,
                              first["shard"]["count"].get<std::int64_t>()));
    if (!seen_shards.insert(i).second)
      throw Error(fmt::format("dataset merge: shard {}/{} given twice ('{}')", i, n, s));
    for (const auto& u : b["units"]) {
      const std::int64_t idx = u["index"].get<std::int64_t>();
      if (idx % n != i) continue;
      const std::string stem = part_stem(idx, u["base_id"].get<std::string>());
      const fs::path marker = dir / (stem + ".json");
      if (!fs::exists(marker))
        throw Error(
            fmt::format("dataset merge: shard '{}' is unfinished (unit {} '{}' missing); resume its build first", s,
                        idx, u["base_id"].get<std::string>()));
      json pj = read_json(marker.string());
      if (pj.value("settings_hash", "") != first.value("settings_hash", ""))
        throw Error(fmt::format("dataset merge: '{}' belongs to another build", marker.string()));
      if (parts.count(idx)) throw Error(fmt::format("dataset merge: unit {} is in two shards", idx));
      parts[idx] = std::move(pj);
      part_dir[idx] = dir;
    }
  }
  const std::int64_t n = first["shard"]["count"].get<std::int64_t>();
  for (const auto& u : first["units"]) {
    const std::int64_t idx = u["index"].get<std::int64_t>();
    if (!parts.count(idx))
      throw Error(fmt::format("dataset merge: no shard holds unit {} ('{}'): shard {}/{} is missing", idx,
                              u["base_id"].get<std::string>(), idx % n, n));
  }
  std::error_code ec;
  fs::create_directories(dst / kPartsDir, ec);
  if (ec) throw IoError(fmt::format("cannot create '{}': {}", (dst / kPartsDir).string(), ec.message()));
  std::vector<json> list;
  for (auto& [idx, pj] : parts) {
    const std::string stem = pj["file"].get<std::string>();
    for (const char* ext : {".jsonl", ".safetensors", ".json"}) {
      const fs::path from = part_dir[idx] / (stem + ext);
      if (!fs::exists(from)) continue;  // a unit without samples has no tensors file
      fs::copy_file(from, dst / (stem + ext), fs::copy_options::overwrite_existing, ec);
      if (ec) throw IoError(fmt::format("cannot copy '{}': {}", from.string(), ec.message()));
    }
    list.push_back(pj);
  }
  json build = first;
  build["shard"] = {{"index", 0}, {"count", 1}};
  write_text_atomic((dst / kBuildFile).string(), build.dump(1));
  json m = make_manifest(build, list, true);
  m["merged_from"] = shards;
  write_text_atomic((dst / kManifest).string(), m.dump(1));

  DatasetCounts res;
  read_counts(m, res);
  res.units_done = res.units_total = static_cast<std::int64_t>(list.size());
  res.complete = true;
  return res;
}

}  // namespace matgraph
