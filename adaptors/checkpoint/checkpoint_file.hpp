// Checkpoints: the complete solver state in a versioned binary file with a checksum,
// written atomically (temporary file, fsync, rename). Plain C++, no VTK.
//
// Layout (little-endian): "DFCKPT1\n", u32 format version, u32 dimension, u64 case
// fingerprint, u64 payload size, u64 FNV-1a checksum of the payload, then the payload:
// time, steps, Verlet counter, removed and released counts, the case text and its
// command-line overrides, and every state array (name, element size, count, bytes).
#pragma once

#include "run/solver.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace df::checkpoint {

inline constexpr std::uint32_t kFormatVersion = 1;

// A checkpoint that cannot be used; the message says why.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CaseSource {
  std::string text;                    // the case file as read
  std::vector<std::string> overrides;  // --set key=value
  std::uint64_t fingerprint() const;
};

void write(const std::filesystem::path& file, const SolverState& state, const CaseSource& source);

struct Checkpoint {
  SolverState state;
  CaseSource source;
};

// Throws CheckpointError: not a checkpoint, another format version, truncated, or a
// checksum that does not match.
Checkpoint read(const std::filesystem::path& file);

// The checkpoints in a folder, newest (highest step) first.
std::vector<std::filesystem::path> list(const std::filesystem::path& dir);

// The file name for a step: checkpoint_000001234.dfc
std::string file_name(std::uint64_t step);

}  // namespace df::checkpoint
