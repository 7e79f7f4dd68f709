#include "teleop/station/transport_overrides.hpp"

#include <CLI/CLI.hpp>

namespace teleop::station {

void addTransportOptions(CLI::App& app, TransportOverrides& overrides) {
  app.add_option("--domain-id", overrides.domain_id, "DDS domain id, overriding the deployment's transport.domain_id")
      ->check(CLI::Range(0, 232));
  app.add_option("--topic-prefix", overrides.topic_prefix, "topic prefix, overriding transport.topic_prefix");
  app.add_option("--participant-profile", overrides.participant_profile,
                 "participant profile in the profiles file, overriding transport.participant_profile");
}

}  // namespace teleop::station
