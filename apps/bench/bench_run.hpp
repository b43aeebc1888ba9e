#pragma once
// Runs a bench: every trial of the spec (or of one shard) as its own
// oto_explore process, `jobs` at a time, into DIR/<world>/<method>/seed-<k>/,
// with stdout and stderr in DIR/logs/<world>/<method>/seed-<k>.log.
//
// On each world the oto trials go first; once they are all finished the
// world's cap is written to DIR/<world>/cap.yaml and the other methods run
// with it (bench_cap.hpp). A shard that cannot see all of a world's oto
// trials (in DIR or a --caps-from folder) runs the other methods with the
// default cap; merge then keeps only those that ended before the real cap.
// With --resume, finished trials are skipped (others' trials that ran past
// their world's cap count as unfinished). SIGINT/SIGTERM/SIGHUP are
// forwarded to the running trials; after they end oto_bench exits 128+signal.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench_spec.hpp"

namespace oto::bench {

struct RunOptions {
  fs::path out;
  fs::path oto_explore;
  int jobs = 1;
  bool resume = false;
  std::vector<fs::path> caps_from;
};

// The resolved worlds and variants are keyed by folder name. Returns the exit
// code: 0 when every trial is finished, 1 if some failed, 128 + signal if
// interrupted. Throws apps::UsageError if out already holds finished trials
// and resume is off.
int run_bench(const BenchSpec& spec, const std::map<std::string, World>& worlds,
              const std::map<std::string, Variant>& variants, const RunOptions& options);

}  // namespace oto::bench
