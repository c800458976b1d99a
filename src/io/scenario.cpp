// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/scenario.hpp"

namespace hovcov::io {

std::string_view to_string(AgentSource v) {
  switch (v) {
    case AgentSource::positions: return "positions";
    case AgentSource::random: return "random";
    case AgentSource::file: return "file";
  }
  return "?";
}

std::string_view to_string(DensityType v) {
  switch (v) {
    case DensityType::uniform: return "uniform";
    case DensityType::gaussian_mixture: return "gaussian_mixture";
    case DensityType::raster: return "raster";
    case DensityType::raster_sequence: return "raster_sequence";
  }
  return "?";
}

std::string_view to_string(CostType v) {
  switch (v) {
    case CostType::sum_sq: return "sum_sq";
    case CostType::sum: return "sum";
    case CostType::pnorm: return "pnorm";
    case CostType::max: return "max";
    case CostType::bistatic_radar: return "bistatic_radar";
  }
  return "?";
}

std::string_view to_string(ControllerType v) {
  switch (v) {
    case ControllerType::gradient: return "gradient";
    case ControllerType::centroid: return "centroid";
    case ControllerType::tracking: return "tracking";
  }
  return "?";
}

std::string_view to_string(IntegratorMethod v) {
  switch (v) {
    case IntegratorMethod::euler: return "euler";
    case IntegratorMethod::rk4: return "rk4";
    case IntegratorMethod::dopri5: return "dopri5";
  }
  return "?";
}

std::string_view to_string(ControlMode v) {
  switch (v) {
    case ControlMode::centralised: return "centralised";
    case ControlMode::decentralised: return "decentralised";
  }
  return "?";
}

std::string_view to_string(NeighbourSet v) {
  switch (v) {
    case NeighbourSet::two_hop: return "two_hop";
    case NeighbourSet::paper: return "paper";
  }
  return "?";
}

std::string_view to_string(DynamicsType v) {
  switch (v) {
    case DynamicsType::single_integrator: return "single_integrator";
    case DynamicsType::unicycle: return "unicycle";
    case DynamicsType::double_integrator: return "double_integrator";
  }
  return "?";
}

}  // namespace hovcov::io
