#pragma once
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace teleop::process {

/// Command-line overrides of a deployment's transport section, so tests and side-by-side runs
/// can move a deployment to a private domain or topic prefix without editing its file.
struct TransportOverrides {
  std::optional<int> domain_id;
  std::optional<std::string> topic_prefix;
  std::optional<std::string> participant_profile;
  /// Directory of the DDS Security PKI, overriding $TELEOP_PKI_DIR and transport.security.pki_dir.
  std::optional<std::string> pki_dir;
};

/// Adds --domain-id, --topic-prefix, --participant-profile and --pki-dir to a command line.
void addTransportOptions(CLI::App& app, TransportOverrides& overrides);

}  // namespace teleop::process
