#pragma once
// The walls of a simulated slave arm's world as a driver param's text (the station writes it,
// the built-in simulation plugins read it): one plane per ';', each
// "px,py,pz,nx,ny,nz,stiffness,damping" (slave base frame; m, unit normal, N/m, N s/m).
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "teleop/bilateral/contact_environment.hpp"

namespace teleop::slave {

inline std::string contactText(const std::vector<bilateral::ContactPlane>& planes) {
  std::string text;
  char number[32];
  for (const bilateral::ContactPlane& plane : planes) {
    if (!text.empty()) text += ';';
    const double values[8] = {plane.point_base.x(),  plane.point_base.y(),  plane.point_base.z(),
                              plane.normal_base.x(), plane.normal_base.y(), plane.normal_base.z(),
                              plane.stiffness,       plane.damping};
    for (int i = 0; i < 8; ++i) {
      std::snprintf(number, sizeof number, "%s%.17g", i ? "," : "", values[i]);
      text += number;
    }
  }
  return text;
}

/// Throws std::runtime_error naming the plane and what is wrong (set-up only); each plane is
/// checked by ContactEnvironment::addPlane.
inline bilateral::ContactEnvironment contactFromText(const std::string& text) {
  bilateral::ContactEnvironment environment;
  std::stringstream planes(text);
  int index = 0;
  for (std::string plane_text; std::getline(planes, plane_text, ';');) {
    ++index;
    std::stringstream items(plane_text);
    std::vector<double> v;
    for (std::string item; std::getline(items, item, ',');) {
      char* end = nullptr;
      const double value = std::strtod(item.c_str(), &end);
      if (item.empty() || end == nullptr || *end != '\0')
        throw std::runtime_error("contact plane " + std::to_string(index) + ": '" + item + "' is no number");
      v.push_back(value);
    }
    if (v.size() != 8)
      throw std::runtime_error("contact plane " + std::to_string(index) + " has " + std::to_string(v.size()) +
                               " values: expected px,py,pz,nx,ny,nz,stiffness,damping");
    bilateral::ContactPlane plane;
    plane.point_base = {v[0], v[1], v[2]};
    plane.normal_base = {v[3], v[4], v[5]};
    plane.stiffness = v[6];
    plane.damping = v[7];
    try {
      environment.addPlane(plane);
    } catch (const std::exception& e) {
      throw std::runtime_error("contact plane " + std::to_string(index) + ": " + e.what());
    }
  }
  return environment;
}

}  // namespace teleop::slave
