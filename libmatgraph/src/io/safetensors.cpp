// safetensors files: an 8-byte little-endian header length, a JSON header, then the raw data.
#include <ATen/ATen.h>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <utility>

#include "matgraph/core.hpp"
#include "matgraph/io.hpp"

namespace matgraph {

namespace {

constexpr std::uint64_t kMaxHeader = 100u * 1024u * 1024u;  // the format's own limit

struct DtypeInfo {
  const char* name;
  at::ScalarType type;
  std::size_t bytes;
};

const DtypeInfo kDtypes[] = {
    {"F64", at::kDouble, 8}, {"F32", at::kFloat, 4}, {"F16", at::kHalf, 2},  {"BF16", at::kBFloat16, 2},
    {"I64", at::kLong, 8},   {"I32", at::kInt, 4},   {"I16", at::kShort, 2}, {"I8", at::kChar, 1},
    {"U8", at::kByte, 1},    {"BOOL", at::kBool, 1},
};

const DtypeInfo* by_name(const std::string& n) {
  for (const auto& d : kDtypes)
    if (n == d.name) return &d;
  return nullptr;
}

const DtypeInfo* by_type(at::ScalarType t) {
  for (const auto& d : kDtypes)
    if (t == d.type) return &d;
  return nullptr;
}

}  // namespace

SafeTensors read_safetensors(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}'", path));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(fmt::format("cannot read '{}'", path));
  return parse_safetensors(bytes.data(), bytes.size(), path);
}

SafeTensors parse_safetensors(const void* bytes, std::size_t size, const std::string& name_for_errors) {
  const std::string& path = name_for_errors;
  const char* base = static_cast<const char*>(bytes);
  const auto file_size = static_cast<std::uint64_t>(size);
  auto bad = [&](const std::string& why) {
    return ParseError(fmt::format("{}: not a valid safetensors file: {}", path, why));
  };
  if (file_size < 8) throw bad("shorter than the 8-byte header length");
  const auto* len_bytes = reinterpret_cast<const unsigned char*>(base);
  std::uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | len_bytes[i];
  if (header_len > kMaxHeader) throw bad(fmt::format("header length {} exceeds 100 MB", header_len));
  if (header_len > file_size - 8)
    throw bad(fmt::format("header length {} exceeds the file size {}", header_len, file_size));
  const std::string header(base + 8, static_cast<std::size_t>(header_len));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(header);
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("header is not JSON: ") + e.what());
  }
  if (!j.is_object()) throw bad("header is not a JSON object");
  const std::uint64_t data_size = file_size - 8 - header_len;
  const char* data = base + 8 + header_len;

  SafeTensors out;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& name = it.key();
    const auto& e = it.value();
    if (name == "__metadata__") {
      if (!e.is_object()) throw bad("__metadata__ is not an object");
      for (auto m = e.begin(); m != e.end(); ++m) {
        if (!m.value().is_string()) throw bad(fmt::format("metadata '{}' is not a string", m.key()));
        out.metadata[m.key()] = m.value().get<std::string>();
      }
      continue;
    }
    if (!e.is_object() || !e.contains("dtype") || !e.contains("shape") || !e.contains("data_offsets"))
      throw bad(fmt::format("tensor '{}' lacks dtype, shape or data_offsets", name));
    if (!e["dtype"].is_string()) throw bad(fmt::format("tensor '{}': dtype is not a string", name));
    const DtypeInfo* dt = by_name(e["dtype"].get<std::string>());
    if (!dt) throw bad(fmt::format("tensor '{}': unsupported dtype '{}'", name, e["dtype"].get<std::string>()));
    const auto& shape_j = e["shape"];
    const auto& off_j = e["data_offsets"];
    if (!shape_j.is_array() || shape_j.size() > 16) throw bad(fmt::format("tensor '{}': bad shape", name));
    if (!off_j.is_array() || off_j.size() != 2 || !off_j[0].is_number_unsigned() || !off_j[1].is_number_unsigned())
      throw bad(fmt::format("tensor '{}': data_offsets must be two non-negative integers", name));
    std::vector<std::int64_t> shape;
    std::uint64_t numel = 1;
    for (const auto& d : shape_j) {
      if (!d.is_number_unsigned())
        throw bad(fmt::format("tensor '{}': shape entries must be non-negative integers", name));
      const std::uint64_t v = d.get<std::uint64_t>();
      if (v != 0 && numel > std::numeric_limits<std::uint64_t>::max() / v / 8)
        throw bad(fmt::format("tensor '{}': shape too large", name));
      numel *= v;
      shape.push_back(static_cast<std::int64_t>(v));
    }
    const std::uint64_t begin = off_j[0].get<std::uint64_t>(), end = off_j[1].get<std::uint64_t>();
    if (begin > end || end > data_size)
      throw bad(
          fmt::format("tensor '{}': data_offsets [{}, {}] outside the {} data bytes", name, begin, end, data_size));
    if (end - begin != numel * dt->bytes)
      throw bad(fmt::format("tensor '{}': {} bytes for {} elements of {}", name, end - begin, numel, dt->name));
    if (end > begin) ranges.emplace_back(begin, end);
    at::Tensor t = at::empty(shape, at::TensorOptions().dtype(dt->type));
    if (numel) std::memcpy(t.data_ptr(), data + begin, end - begin);  // little-endian hosts
    out.tensors[name] = t;
  }
  std::sort(ranges.begin(), ranges.end());
  for (std::size_t i = 1; i < ranges.size(); ++i)
    if (ranges[i].first < ranges[i - 1].second) throw bad("tensors overlap in the data section");
  return out;
}

void write_safetensors(const std::string& path, const std::map<std::string, at::Tensor>& tensors,
                       const std::map<std::string, std::string>& metadata) {
  nlohmann::json header = nlohmann::json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  std::vector<at::Tensor> blobs;
  std::uint64_t offset = 0;
  for (const auto& [name, t0] : tensors) {
    if (name == "__metadata__") throw IoError("write_safetensors: '__metadata__' is not a valid tensor name");
    if (!t0.defined()) throw IoError(fmt::format("write_safetensors: tensor '{}' is undefined", name));
    at::Tensor t = t0.detach().cpu().contiguous();
    const DtypeInfo* dt = by_type(t.scalar_type());
    if (!dt) throw IoError(fmt::format("write_safetensors: tensor '{}' has an unsupported dtype", name));
    const std::uint64_t bytes = static_cast<std::uint64_t>(t.numel()) * dt->bytes;
    header[name] = {{"dtype", dt->name}, {"shape", t.sizes().vec()}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
    blobs.push_back(t);
  }
  std::string h = header.dump();
  while ((8 + h.size()) % 8) h.push_back(' ');  // align the data section to 8 bytes
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(fmt::format("cannot write '{}'", path));
    unsigned char len[8];
    std::uint64_t n = h.size();
    for (int i = 0; i < 8; ++i) len[i] = static_cast<unsigned char>((n >> (8 * i)) & 0xff);
    out.write(reinterpret_cast<const char*>(len), 8);
    out.write(h.data(), static_cast<std::streamsize>(h.size()));
    for (const auto& t : blobs)
      out.write(static_cast<const char*>(t.data_ptr()), static_cast<std::streamsize>(t.numel() * t.element_size()));
    if (!out) throw IoError(fmt::format("cannot write '{}'", path));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(fmt::format("cannot write '{}': rename failed", path));
  }
}

}  // namespace matgraph
