#include "teleop/process/command_line.hpp"

#include <CLI/CLI.hpp>
#include <cstdlib>

#include "teleop/config/parameter_table.hpp"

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

CLI::Validator declaredRange(const std::string& file, const std::string& section, const std::string& key) {
  const config::Parameter& declared = config::parameter(file, section, key);
  return CLI::Validator(
      [&declared](const std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !declared.inRange(value))  // inRange refuses NaN
          return "'" + text + "' is out of range (expected " + declared.expected() + ")";
        return {};
      },
      declared.expected());
}

double declaredDefault(const std::string& file, const std::string& section, const std::string& key) {
  return std::strtod(config::parameter(file, section, key).default_text.c_str(), nullptr);
}

}  // namespace teleop::process
