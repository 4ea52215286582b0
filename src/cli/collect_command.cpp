// obs_track collect DIR: merges the run results in a sweep's output directory (written by
// one sweep or by its shards, on one machine or many) into DIR/runs.csv and DIR/aggregate.csv.

#include <cstdio>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "obs_track/sweep/directory_lock.hpp"
#include "obs_track/sweep/run_store.hpp"

namespace obs_track::cli {

namespace {

int collect(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(fs::path(dir) / "plan.csv")) {
    std::cerr << "obs_track collect: " << dir << ": no plan.csv (expected the output directory of obs_track sweep)\n";
    return kExitBadInput;
  }
  sweep::CollectCounts counts;
  try {
    // Exclusive: not while a sweep or a shard is still writing into it.
    const sweep::DirectoryLock lock = sweep::DirectoryLock::acquire(dir, std::nullopt);
    sweep::remove_temporaries(dir);
    counts = sweep::collect_tables(dir);
  } catch (const std::exception& e) {
    std::cerr << "obs_track collect: " << e.what() << '\n';
    return kExitFailure;
  }
  for (const std::string& problem : counts.refused)
    std::cerr << "obs_track collect: " << problem << " (counted missing)\n";
  std::printf("%s: %zu ok, %zu failed, %zu missing -> %s/runs.csv, %s/aggregate.csv\n", dir.c_str(), counts.ok,
              counts.failed, counts.missing, dir.c_str(), dir.c_str());
  if (counts.missing > 0)
    std::cerr << "obs_track collect: " << counts.missing << " runs have no result yet (status missing in runs.csv"
              << (counts.stale > 0 ? "; " + std::to_string(counts.stale) + " of them hold a stale result.csv, of another "
                                     "plan or edited" : std::string())
              << "); run the missing shards (or the sweep again) and collect again\n";
  return counts.failed == 0 && counts.missing == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Action add_collect_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("collect", "Merge a sweep's (or its shards') results into runs.csv and aggregate.csv");
  cmd->add_option("dir", *dir, "The sweep's output directory")->required();
  return [dir] { return collect(*dir); };
}

}  // namespace obs_track::cli
