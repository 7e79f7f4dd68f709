#pragma once
#include <optional>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace teleop::process {

/// Parses a command line the way every process of the system does: --help prints the usage and
/// gives exit code 0, a usage error prints its message and gives 2. std::nullopt: go on.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

/// An option naming a file that must exist (a deployment, scenario or robot file); its default,
/// when `path` has one, is shown in --help.
CLI::Option* addFileOption(CLI::App& app, const std::string& name, std::string& path,
                           const std::string& description);

}  // namespace teleop::process
