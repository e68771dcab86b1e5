// Deterministic parts of a suite (`mrtsltp run DIR --shard I/N`, docs/scale.md): a scenario (or
// sweep variant) belongs to part 1 + FNV-1a-64(name) mod N. The part depends on the name alone,
// so adding or removing a file moves no other scenario, and every machine agrees.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace mrtsltp::app {

struct Shard {
  std::uint64_t index = 1;  // 1..count
  std::uint64_t count = 1;
  std::string source;  // "--shard", or the environment variables it came from
};

// FNV-1a, 64 bits, over the bytes of the name.
std::uint64_t fnv1a64(const std::string& text);
// The part (1..count) that `name` belongs to.
std::uint64_t shard_of(const std::string& name, std::uint64_t count);

// `--shard I/N` (1 <= I <= N); throws UsageError naming the option.
Shard parse_shard(const std::string& text);
// Without --shard: a job array of the environment, if it names one (Kubernetes Indexed Jobs:
// JOB_COMPLETION_INDEX, 0-based, with MRTSLTP_SHARD_COUNT; Slurm: SLURM_ARRAY_TASK_ID less
// SLURM_ARRAY_TASK_MIN, with SLURM_ARRAY_TASK_COUNT). Throws UsageError for values that do not
// make a part, naming the variable.
std::optional<Shard> shard_from_environment();

}  // namespace mrtsltp::app
