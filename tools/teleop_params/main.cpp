// teleop-params: the declared configuration keys (common/config/src/parameter_table.cpp) as the
// Markdown of docs/parameters.md. The test parameters_doc compares the two.
#include <CLI/CLI.hpp>

#include <iostream>

#include "teleop/config/parameter_table.hpp"

int main(int argc, char** argv) {
  CLI::App app{"teleop-params: every key of the deployment, scenario, robot and constraints files"};
  bool markdown = false;
  app.add_flag("--markdown", markdown, "print the reference table of docs/parameters.md");
  CLI11_PARSE(app, argc, argv);
  if (!markdown) {
    std::cerr << app.help();
    return 2;
  }
  std::cout << teleop::config::parameterTableMarkdown();
  return 0;
}
