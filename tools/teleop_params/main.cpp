// teleop-params: the declared configuration keys (common/config/src/parameter_table.cpp) as the
// Markdown of docs/parameters.md, or as the JSON of config/parameters.json, which the report, the
// viewer tests and the benchmarks read defaults from. The test parameters_doc compares both.
#include <CLI/CLI.hpp>

#include <iostream>
#include <nlohmann/json.hpp>

#include "teleop/config/parameter_table.hpp"

namespace {

const char* typeName(teleop::config::ParameterType type) {
  using T = teleop::config::ParameterType;
  switch (type) {
    case T::kNumber: return "number";
    case T::kInteger: return "integer";
    case T::kBoolean: return "boolean";
    case T::kText: return "text";
    case T::kChoice: return "choice";
    case T::kAngle: return "angle";
    case T::kNumbers: return "numbers";
    case T::kFile: return "file";
    case T::kSection: return "section";
    case T::kList: return "list";
    case T::kAny: return "any";
  }
  return "any";
}

nlohmann::json bound(const std::optional<teleop::config::Bound>& b) {
  if (!b) return nullptr;
  return {{"value", b->value}, {"inclusive", b->inclusive}};
}

/// {"<file>": {"<section path>": {"<key>": {...}}}}: a key's default as the docs show it.
nlohmann::json parameterTableJson() {
  nlohmann::json all = nlohmann::json::object();
  for (const teleop::config::ParameterSection& section : teleop::config::parameterTable()) {
    nlohmann::json& keys = all[section.file][section.path];
    keys = nlohmann::json::object();
    for (const teleop::config::Parameter& p : section.parameters) {
      keys[p.key] = {{"type", typeName(p.type)},   {"required", p.required}, {"default", p.default_text},
                     {"unit", p.unit},             {"min", bound(p.min)},    {"max", bound(p.max)},
                     {"choices", p.choices},       {"count", p.count},       {"expected", p.expected()},
                     {"description", p.description}};
    }
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop-params: every key of the deployment, scenario, robot and constraints files"};
  bool markdown = false;
  bool json = false;
  app.add_flag("--markdown", markdown, "print the reference table of docs/parameters.md");
  app.add_flag("--json", json,
               "print every key as JSON: {file: {section: {key: {type, required, default, unit, min, max, ...}}}} "
               "(config/parameters.json)");
  CLI11_PARSE(app, argc, argv);
  if (markdown == json) {
    std::cerr << "teleop-params: give one of --markdown or --json\n" << app.help();
    return 2;
  }
  if (markdown) {
    std::cout << teleop::config::parameterTableMarkdown();
  } else {
    std::cout << parameterTableJson().dump(1) << "\n";
  }
  return 0;
}
