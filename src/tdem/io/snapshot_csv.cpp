#include "tdem/io/snapshot_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <vector>

namespace tdem::io {

std::string snapshot_name(long index) {
  return fmt::format("snapshot_{:06d}.csv", index);
}

template <int D>
std::string snapshot_header() {
  if constexpr (D == 2) {
    return "id,x,y,vx,vy,w,radius,temperature,heat_rate,material\n";
  } else {
    return "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,temperature,heat_rate,material\n";
  }
}

template <int D>
std::string snapshot_csv(const Simulation<D>& sim) {
  const auto& p = sim.particles;
  fmt::memory_buffer out;
  const std::string header = snapshot_header<D>();
  out.append(header.data(), header.data() + header.size());
  auto it = std::back_inserter(out);
  // rows in id order (the engine keeps the particles in a spatial order)
  std::vector<std::size_t> rows(p.size());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::sort(rows.begin(), rows.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (const std::size_t i : rows) {
    fmt::format_to(it, "{}", p.id[i]);
    for (int d = 0; d < D; ++d) fmt::format_to(it, ",{:.10g}", p.x[i][d]);
    for (int d = 0; d < D; ++d) fmt::format_to(it, ",{:.8g}", p.v[i][d]);
    if constexpr (D == 2) {
      fmt::format_to(it, ",{:.8g}", p.w[i]);
    } else {
      for (int d = 0; d < 3; ++d) fmt::format_to(it, ",{:.8g}", p.w[i][d]);
    }
    fmt::format_to(it, ",{:.10g},{:.10g},{:.6g},{}\n", p.radius[i], p.temperature[i],
                   p.heat_rate[i], sim.materials[p.material[i]].name);
  }
  return fmt::to_string(out);
}

template std::string snapshot_header<2>();
template std::string snapshot_header<3>();
template std::string snapshot_csv<2>(const Simulation<2>&);
template std::string snapshot_csv<3>(const Simulation<3>&);

}  // namespace tdem::io
