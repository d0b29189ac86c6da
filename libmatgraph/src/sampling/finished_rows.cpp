// Shrinking a lockstep decode as its samples finish.
#include "sampling/internal.hpp"

namespace matgraph::sampling_detail {

bool drop_finished_rows(std::vector<std::size_t>& alive, const std::function<bool(std::size_t)>& done, DecodeState& st,
                        DecodeState* su) {
  std::vector<std::int64_t> rows;
  for (std::size_t j = 0; j < alive.size(); ++j)
    if (!done(alive[j])) rows.push_back(static_cast<std::int64_t>(j));
  if (rows.empty()) return false;
  if (rows.size() * 8 <= alive.size() * 7) {  // (each drop copies the caches' filled steps)
    keep_rows(st, rows);
    if (su) keep_rows(*su, rows);
    std::vector<std::size_t> kept;
    for (std::int64_t j : rows) kept.push_back(alive[static_cast<std::size_t>(j)]);
    alive = std::move(kept);
  }
  return true;
}

}  // namespace matgraph::sampling_detail
