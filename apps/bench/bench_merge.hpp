#pragma once
// `oto_bench merge --out DIR SHARD_DIR...`: brings the finished trials of
// shard folders (or of any bench folders) together in DIR, hard-linking their
// files (copying across file systems), each trial staged in
// seed-<k>.partial-merge-PID/ and renamed into place. A trial already
// finished in DIR is kept; of two shards holding the same trial the first
// wins. The shards' manifests must agree on trials, seed base and cap factor;
// DIR's manifest lists the union of their worlds and methods. Trials of other
// methods that a shard ran without the cap and that ran past it are not
// merged (they need `oto_bench --resume --out DIR`). The caller writes the report.

#include <filesystem>
#include <vector>

namespace oto::bench {

struct MergeCounts {
  size_t merged = 0;      // linked or copied into DIR
  size_t kept = 0;        // already finished in DIR
  size_t duplicates = 0;  // in more than one shard
  size_t past_cap = 0;    // left out
};

// Throws apps::UsageError for bad folders and InputError for disagreeing manifests.
MergeCounts merge_shards(const std::filesystem::path& out,
                         const std::vector<std::filesystem::path>& shards);

}  // namespace oto::bench
