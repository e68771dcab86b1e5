#include "shard.hpp"

#include <cstdlib>

#include "commands.hpp"

namespace mrtsltp::app {

namespace {

// A whole number 0..2^32, or nothing.
std::optional<std::uint64_t> whole_number(const std::string& text) {
  if (text.empty() || text.size() > 10 || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const std::uint64_t v = std::stoull(text);
  if (v > (std::uint64_t{1} << 32)) return std::nullopt;
  return v;
}

const char* environment(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

std::uint64_t environment_number(const char* name) {
  const std::optional<std::uint64_t> v = whole_number(environment(name));
  if (!v)
    throw UsageError(std::string(name) + ": '" + environment(name) + "' is not a whole number");
  return *v;
}

}  // namespace

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;  // the FNV offset basis
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;  // the FNV prime
  }
  return hash;
}

std::uint64_t shard_of(const std::string& name, std::uint64_t count) {
  return 1 + fnv1a64(name) % count;
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const std::optional<std::uint64_t> index =
      slash == std::string::npos ? std::nullopt : whole_number(text.substr(0, slash));
  const std::optional<std::uint64_t> count =
      slash == std::string::npos ? std::nullopt : whole_number(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *index < 1 || *index > *count)
    throw UsageError("--shard: '" + text + "' is not I/N with 1 <= I <= N, e.g. 2/3");
  return {*index, *count, "--shard"};
}

std::optional<Shard> shard_from_environment() {
  if (environment("JOB_COMPLETION_INDEX")) {
    if (!environment("MRTSLTP_SHARD_COUNT"))
      throw UsageError(
          "JOB_COMPLETION_INDEX: set MRTSLTP_SHARD_COUNT to the Job's completions as well");
    const std::uint64_t index = environment_number("JOB_COMPLETION_INDEX");
    const std::uint64_t count = environment_number("MRTSLTP_SHARD_COUNT");
    if (count < 1 || index >= count)
      throw UsageError("JOB_COMPLETION_INDEX: " + std::to_string(index) +
                       " is not below MRTSLTP_SHARD_COUNT " + std::to_string(count));
    return Shard{index + 1, count, "JOB_COMPLETION_INDEX"};
  }
  if (environment("SLURM_ARRAY_TASK_ID") && environment("SLURM_ARRAY_TASK_COUNT")) {
    const std::uint64_t id = environment_number("SLURM_ARRAY_TASK_ID");
    const std::uint64_t min =
        environment("SLURM_ARRAY_TASK_MIN") ? environment_number("SLURM_ARRAY_TASK_MIN") : 0;
    const std::uint64_t count = environment_number("SLURM_ARRAY_TASK_COUNT");
    if (count < 1 || id < min || id - min >= count)
      throw UsageError("SLURM_ARRAY_TASK_ID: " + std::to_string(id) +
                       " less SLURM_ARRAY_TASK_MIN " + std::to_string(min) +
                       " is not below SLURM_ARRAY_TASK_COUNT " + std::to_string(count) +
                       " (use a contiguous --array)");
    return Shard{id - min + 1, count, "SLURM_ARRAY_TASK_ID"};
  }
  return std::nullopt;
}

}  // namespace mrtsltp::app
