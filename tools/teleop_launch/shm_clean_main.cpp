// teleop-shm-clean: removes the Fast DDS shared-memory port files of given DDS domains that no
// running process maps (the naming rule of tools/teleop_launch/shm_cleanup.cpp), for scripts that
// start DDS processes without teleop-launch (bench/latency/run_latency.sh). Run it only after
// every participant of those domains is gone.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "shm_cleanup.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-shm-clean: remove the unused Fast DDS shared-memory port files of DDS domains"};
  std::vector<std::uint32_t> domains;
  bool quiet = false;
  app.add_option("domain_ids", domains, "DDS domain ids (ports 7400 + 250 d .. + 249)")
      ->required()
      ->check(CLI::Range(0, 232));
  app.add_flag("-q,--quiet", quiet, "print nothing");
  CLI11_PARSE(app, argc, argv);
  int removed = 0;
  for (const std::uint32_t domain : domains) removed += teleop::launch::removeUnusedPortFiles(domain);
  if (!quiet) std::printf("teleop-shm-clean: removed %d unused port file(s)\n", removed);
  return 0;
}
