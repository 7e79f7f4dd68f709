#pragma once
#include <string>
#include <vector>

#include "teleop/config/parameter.hpp"

namespace teleop::config {

/// Every key a deployment, scenario, robot or constraints file may hold, section by section
/// (common/config/src/parameter_table.cpp). Built once; set-up only.
const std::vector<ParameterSection>& parameterTable();

/// The section `path` of `file` ("deployment", "slave_station.ik"); throws std::logic_error when
/// it is not declared.
const ParameterSection& parameterSection(const std::string& file, const std::string& path);

/// One declaration: parameter("deployment", "mapper", "scale_translation").
const Parameter& parameter(const std::string& file, const std::string& path, const std::string& key);

/// docs/parameters.md: the table as Markdown (teleop-params --markdown prints it).
std::string parameterTableMarkdown();

}  // namespace teleop::config
