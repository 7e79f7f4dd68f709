#include "teleop/process/command_line.hpp"

#include <CLI/CLI.hpp>

namespace teleop::process {

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

CLI::Option* addFileOption(CLI::App& app, const std::string& name, std::string& path,
                           const std::string& description) {
  CLI::Option* option = app.add_option(name, path, description)->check(CLI::ExistingFile);
  if (!path.empty()) option->capture_default_str();
  return option;
}

}  // namespace teleop::process
