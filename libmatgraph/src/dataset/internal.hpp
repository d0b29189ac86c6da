#pragma once
// Internal to the dataset area: hashing, random draws and the on-disk part format shared by the
// build, merge and reader files.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/hash.hpp"
#include "matgraph/dataset.hpp"
#include "matgraph/io.hpp"

namespace matgraph::dataset_detail {

/// What captions read from one sample's maps (batch item `index`): colour words of the darker and
/// of the lighter half of the albedo's pixels (empty where a half is empty), mean roughness and
/// metallic, mean tilt of the normals, and the albedo's luminance (H x W).
struct MapReading {
  std::string dark_colour, light_colour;
  double roughness = 0.0, metallic = 0.0, tilt = 0.0;
  at::Tensor luminance;
};
MapReading read_maps(const Maps& maps, std::int64_t index);

using core_detail::fnv1a;  // FNV-1a 64-bit hash, chained with its second argument
using core_detail::mix;    // a well-mixed 64-bit value from two

/// A platform-independent random source (std distributions differ across standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() { return s_ = mix(s_, 0x2545F4914F6CDD1Dull); }
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) / 9007199254740992.0; }  // (0, 1)
  double normal();
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }

 private:
  std::uint64_t s_;
};

/// True for the output usages a dataset keeps.
bool is_pbr_usage(const std::string& usage);

}  // namespace matgraph::dataset_detail

namespace matgraph::dataset_detail {

using matgraph::read_text;
using matgraph::write_text_atomic;

/// Names inside a dataset folder.
inline const char* kManifest = "manifest.json";
inline const char* kBuildFile = "build.json";
inline const char* kPartsDir = "parts";

/// File stem of a unit's part ("parts/00012-brick_wall_clean").
std::string part_stem(std::int64_t unit, const std::string& base_id);

}  // namespace matgraph::dataset_detail

namespace matgraph::dataset_detail {
/// The manifest of a build (build.json content) and its finished parts' summaries.
nlohmann::ordered_json make_manifest(const nlohmann::ordered_json& build,
                                     const std::vector<nlohmann::ordered_json>& parts, bool complete);
/// Fills the step counts, samples, train and val of `res` from a manifest.
void read_counts(const nlohmann::ordered_json& manifest, DatasetCounts& res);
/// A JSON file; IoError / ParseError naming it.
nlohmann::ordered_json read_json(const std::string& path);
}  // namespace matgraph::dataset_detail
