#include "teleop/process/transport_overrides.hpp"

#include <CLI/CLI.hpp>

#include "teleop/transport/participant_defaults.hpp"

namespace teleop::process {

void addTransportOptions(CLI::App& app, TransportOverrides& overrides) {
  app.add_option("--domain-id", overrides.domain_id,
                 "DDS domain id, overriding the deployment's transport.domain_id")
      ->check(CLI::Range(0, transport::kMaxDomainId));
  app.add_option("--topic-prefix", overrides.topic_prefix, "topic prefix, overriding transport.topic_prefix");
  app.add_option("--participant-profile", overrides.participant_profile,
                 "participant profile in the profiles file, overriding transport.participant_profile");
  app.add_option("--pki-dir", overrides.pki_dir,
                 "DDS Security PKI directory (deploy/security/make_pki.sh), overriding $TELEOP_PKI_DIR and "
                 "transport.security.pki_dir");
}

}  // namespace teleop::process
