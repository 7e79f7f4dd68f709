#pragma once
#include <optional>

namespace CLI {
class App;
}

namespace teleop::process {

/// Parses a command line the way every process of the system does: --help prints the usage and
/// gives exit code 0, a usage error prints its message and gives 2. std::nullopt: go on.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

}  // namespace teleop::process
