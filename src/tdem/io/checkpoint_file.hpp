#pragma once
// The checkpoint file (docs/RELIABILITY.md): a fixed header (magic "TDEMCKPT", format
// version, dimension, the sizes of the native records, payload length, FNV-1a 64 checksum
// of the payload) and the payload, an archive of the run's state. Written to a temporary
// file, flushed to disk and renamed, so a crash or a full disk mid-write leaves the
// previous checkpoint intact.
#include <cstdint>
#include <filesystem>
#include <string>

namespace tdem::io {

/// Format version of the payload; a checkpoint of another version is refused (2: contact
/// history stored as columns).
constexpr std::uint32_t kCheckpointVersion =
    6;  // 3: wall contact data per candidate slot; pair history and conductances in one buffer;
        // 4: no conductance column (it follows from the stiffness column); 5: stages' loop
        // clock; 6: the contact laws' history columns, the law's contact radius kept instead
        // of the tangential stiffness, the plastic-work accounts

/// FNV-1a 64-bit hash of bytes.
std::uint64_t fnv1a64(const void* data, std::size_t size);

/// Writes header + payload atomically and durably; throws OutputError.
void write_checkpoint_file(const std::filesystem::path& file, int dimension,
                           const std::string& payload);

/// Reads and checks a checkpoint; returns its payload and sets dimension. Throws
/// InputError (key "--resume") for a missing, foreign, damaged or incompatible file.
std::string read_checkpoint_file(const std::filesystem::path& file, int& dimension);

}  // namespace tdem::io
