#include "tdem/io/checkpoint_file.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <fstream>
#include <iterator>

#include "tdem/contact/contact_history.hpp"
#include "tdem/core/error.hpp"
#include "tdem/io/run_directory.hpp"

namespace tdem::io {

namespace {

constexpr std::array<char, 8> kMagic = {'T', 'D', 'E', 'M', 'C', 'K', 'P', 'T'};

struct Header {
  std::array<char, 8> magic = kMagic;
  std::uint32_t version = kCheckpointVersion;
  std::uint32_t dimension = 0;
  // native record sizes: a checkpoint moves only between builds that agree on them
  std::uint32_t size_long = sizeof(long);
  std::uint32_t size_history3 = sizeof(ContactHistory<3>);
  std::uint64_t payload_bytes = 0;
  std::uint64_t payload_checksum = 0;
};
static_assert(sizeof(Header) == 40);

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

void write_checkpoint_file(const std::filesystem::path& file, int dimension,
                           const std::string& payload) {
  Header h;
  h.dimension = static_cast<std::uint32_t>(dimension);
  h.payload_bytes = payload.size();
  h.payload_checksum = fnv1a64(payload.data(), payload.size());
  std::string bytes(sizeof(Header), '\0');
  std::memcpy(bytes.data(), &h, sizeof(Header));
  bytes += payload;
  write_file_atomically(file, bytes, true);
}

std::string read_checkpoint_file(const std::filesystem::path& file, int& dimension) {
  const std::string name = file.string();
  auto refuse = [&](const std::string& why) { throw InputError(name, 0, "--resume", why); };
  std::ifstream in(file, std::ios::binary);
  if (!in) refuse("no checkpoint here (the run wrote none yet, or the folder is not a run folder)");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof(Header) || std::memcmp(bytes.data(), kMagic.data(), 8) != 0)
    refuse("not a tdem checkpoint (wrong magic bytes)");
  Header h;
  std::memcpy(&h, bytes.data(), sizeof(Header));
  if (h.version != kCheckpointVersion)
    refuse(fmt::format("checkpoint format version {}, this tdem reads version {}", h.version,
                       kCheckpointVersion));
  if (h.dimension != 2 && h.dimension != 3)
    refuse(fmt::format("damaged header: dimension {}", h.dimension));
  if (h.size_long != sizeof(long) || h.size_history3 != sizeof(ContactHistory<3>))
    refuse("written by a tdem build with other record sizes (another platform or version)");
  if (h.payload_bytes != bytes.size() - sizeof(Header))
    refuse(fmt::format("truncated or damaged: {} payload bytes, the header says {}",
                       bytes.size() - sizeof(Header), h.payload_bytes));
  if (fnv1a64(bytes.data() + sizeof(Header), h.payload_bytes) != h.payload_checksum)
    refuse("damaged: the checksum does not match the contents");
  dimension = static_cast<int>(h.dimension);
  return bytes.substr(sizeof(Header));
}

}  // namespace tdem::io
