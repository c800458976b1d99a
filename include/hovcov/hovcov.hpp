// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Umbrella header of hovcov::core: every public header of the library's modules (geometry,
/// voronoi, density, cost, quadrature, coverage, control). Link `hovcov::core`.
///
/// `hovcov::io` (scenario files, JSON) and `hovcov::render` (PNG figures) are separate targets
/// with their own headers under hovcov/io/ and hovcov/render/, not included here, so that a
/// user of the core needs none of their dependencies. The public headers include only the
/// standard library, Eigen and each other; CGAL, Boost and oneTBB stay inside the library.
#include "hovcov/config.hpp"
#include "hovcov/error.hpp"

#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/vec2.hpp"

#include "hovcov/voronoi/order_k_diagram.hpp"

#include "hovcov/density/density.hpp"
#include "hovcov/density/function_density.hpp"
#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/density/grey_image.hpp"
#include "hovcov/density/raster_density.hpp"
#include "hovcov/density/raster_grid.hpp"
#include "hovcov/density/uniform_density.hpp"

#include "hovcov/cost/autodiff_cost.hpp"
#include "hovcov/cost/bistatic_radar.hpp"
#include "hovcov/cost/cost_function.hpp"
#include "hovcov/cost/make_cost.hpp"
#include "hovcov/cost/max.hpp"
#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum.hpp"
#include "hovcov/cost/sum_sq.hpp"

#include "hovcov/quadrature/adaptive_integration.hpp"
#include "hovcov/quadrature/fan_triangulation.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"
#include "hovcov/quadrature/quadrature_config.hpp"
#include "hovcov/quadrature/raster_clipping.hpp"
#include "hovcov/quadrature/triangle_rule.hpp"

#include "hovcov/coverage/coverage_config.hpp"
#include "hovcov/coverage/evaluate.hpp"

#include "hovcov/control/agent_dynamics.hpp"
#include "hovcov/control/controller.hpp"
#include "hovcov/control/decentralised.hpp"
#include "hovcov/control/events.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/control/velocity_law.hpp"
