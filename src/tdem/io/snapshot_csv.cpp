#include "tdem/io/snapshot_csv.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <vector>

#include "tdem/io/run_directory.hpp"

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
void write_snapshot_csv(const Simulation<D>& sim, const TextSink& sink) {
  const auto& p = sim.particles;
  sink(snapshot_header<D>());
  // rows in id order (the engine keeps the particles in a spatial order)
  std::vector<std::size_t> rows(p.size());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::sort(rows.begin(), rows.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  // positions, radius and temperature with 10 significant digits, velocities and spins
  // with 8, the heat rate with 6 (compiled formats: the specifications are parsed once)
  auto format_rows = [&](std::size_t lo, std::size_t hi, fmt::memory_buffer& out) {
    auto it = std::back_inserter(out);
    for (std::size_t k = lo; k < hi; ++k) {
      const std::size_t i = rows[k];
      const auto& x = p.x[i];
      const auto& v = p.v[i];
      const auto& w = p.w[i];
      if constexpr (D == 2) {
        fmt::format_to(it, FMT_COMPILE("{},{:.10g},{:.10g},{:.8g},{:.8g},{:.8g},"), p.id[i], x[0],
                       x[1], v[0], v[1], w);
      } else {
        fmt::format_to(it,
                       FMT_COMPILE("{},{:.10g},{:.10g},{:.10g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},"
                                   "{:.8g},"),
                       p.id[i], x[0], x[1], x[2], v[0], v[1], v[2], w[0], w[1], w[2]);
      }
      fmt::format_to(it, FMT_COMPILE("{:.10g},{:.10g},{:.6g},{}\n"), p.radius[i], p.temperature[i],
                     p.heat_rate[i], sim.materials[p.material[i]].name);
    }
  };
  format_in_blocks(rows.size(), sim.thread_count(), format_rows, sink);
}

template <int D>
std::string snapshot_csv(const Simulation<D>& sim) {
  std::string text;
  write_snapshot_csv(sim, [&](std::string_view piece) { text.append(piece); });
  return text;
}

template <int D>
void write_snapshot_csv_file(const Simulation<D>& sim, const std::filesystem::path& file) {
  AtomicFileWriter out(file);
  write_snapshot_csv(sim, [&](std::string_view piece) { out.write(piece); });
  out.commit();
}

template std::string snapshot_header<2>();
template std::string snapshot_header<3>();
template void write_snapshot_csv<2>(const Simulation<2>&, const TextSink&);
template void write_snapshot_csv<3>(const Simulation<3>&, const TextSink&);
template std::string snapshot_csv<2>(const Simulation<2>&);
template std::string snapshot_csv<3>(const Simulation<3>&);
template void write_snapshot_csv_file<2>(const Simulation<2>&, const std::filesystem::path&);
template void write_snapshot_csv_file<3>(const Simulation<3>&, const std::filesystem::path&);

}  // namespace tdem::io
