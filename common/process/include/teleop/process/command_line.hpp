#pragma once
#include <optional>
#include <string>

namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace teleop::process {

/// Parses a command line the way every process of the system does: --help prints the usage and
/// gives exit code 0, a usage error prints its message and gives 2. std::nullopt: go on.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

/// An option naming a file that must exist (a deployment, scenario or robot file); its default,
/// when `path` has one, is shown in --help.
CLI::Option* addFileOption(CLI::App& app, const std::string& name, std::string& path,
                           const std::string& description);

/// A check that an option's value is within the bounds the config key `file`:`section`.`key`
/// declares (docs/parameters.md), for an option that stands for that key: it refuses what the
/// file would, with the key's "expected ...".
CLI::Validator declaredRange(const std::string& file, const std::string& section, const std::string& key);

/// The declared default of a numeric config key.
double declaredDefault(const std::string& file, const std::string& section, const std::string& key);

}  // namespace teleop::process
