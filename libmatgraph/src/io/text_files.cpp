// Whole-file text reading and atomic writing, shared by every area that keeps JSON files.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "matgraph/io.hpp"

namespace matgraph {

namespace fs = std::filesystem;

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw IoError(fmt::format("cannot write '{}'", tmp));
    f << text;
    f.flush();
    if (!f) throw IoError(fmt::format("cannot write '{}' (disk full?)", tmp));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw IoError(fmt::format("cannot rename '{}' to '{}': {}", tmp, path, why));
  }
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw IoError(fmt::format("cannot read '{}'", path));
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

}  // namespace matgraph
