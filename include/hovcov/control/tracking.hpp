// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The feed-forward term of the tracking law for a density that moves (docs/mathematics.md,
/// "Densities that move"; Lee, Diaz-Mercado and Egerstedt 2013/2015).
///
/// In: the order-k diagram at positions P, the coverage evaluation at time t (M_{W_i}, C_{W_i}),
/// the density over time, t. Out: dC_{W_i}/dt at fixed P for every agent (\#n by 2):
///   dM_i/dt = integral over W_i of dphi/dt,   dF_i/dt = integral over W_i of q dphi/dt,
///   dC_{W_i}/dt = (dF_i/dt - C_{W_i} dM_i/dt) / M_{W_i}     (0 when M_{W_i} = 0).
/// The integrals are taken cell by cell (each cell of P_i once per owner) with the adaptive
/// Gauss rules of hovcov/quadrature (relative tolerance `rel_tol`, absolute floor rel_tol times
/// the cell's mass per unit time), each cell into its own slot in parallel and each agent's sum
/// in ascending cell order: the result is the same for any thread count.
///
/// The tracking law (`Law::tracking`, controller.hpp). With e = C_W - P (all agents),
/// de/dt = dC/dt|_P + J dP/dt - dP/dt, J = dC_W/dP; asking de/dt = -gain e gives Lee et al.'s law
///   dP/dt = (I - J)^-1 b,   b = gain (C_W - P) + dC_W/dt|_P,
/// taken as the Neumann series x_0 = b, x_{j+1} = b + J x_j with `tracking_terms` = m products
/// (m = 0: dP/dt = b, the local zeroth-order law, which assumes J dP/dt small; m = 1: Lee et al.'s
/// (I + J) b). J x is a central difference of C_W along x (two diagrams and evaluations at
/// P +- h x, h = config::tracking_jacobian_step * diam Q / max_i |x_i|), so m > 0 is centralised
/// and costs 2m extra evaluations per right-hand side. The series converges when the spectral
/// radius of J is below 1 (near a centroidal configuration, as in Lloyd's method).
#include "hovcov/control/controller.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/density/density_over_time.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::control {

/// dC_{W_i}/dt at fixed positions (see the file comment).
/// @param[in] diagram     the order-k diagram
/// @param[in] evaluation  its evaluation under phi(., t) (mass_W, centroid_W, cell_mass)
/// @param[in] density     phi over time (its `rate` is integrated)
/// @param[in] t           the time
/// @param[in] rel_tol     relative accuracy of the integrals, > 0
/// @return \#n by 2
Points centroid_rates(const OrderKDiagram& diagram, const coverage::Evaluation& evaluation,
                      const DensityOverTime& density, double t, double rel_tol);

/// What the tracking law adds to the centroid law gain (C_W - P): (I - J)^-1 b - gain (C_W - P),
/// with the Neumann series cut after `options.tracking_terms` products (see the file comment).
/// @param[in] options     gain, tracking_terms
/// @param[in] diagram     the order-k diagram of the positions (its sites, region and order)
/// @param[in] evaluation  its evaluation under `phi_t`
/// @param[in] phi_t       phi(., t)
/// @param[in] cost        f
/// @param[in] density     phi over time
/// @param[in] t           the time
/// @param[in] rel_tol     the quadrature's relative accuracy
/// @return \#n by 2
Points tracking_feedforward(const ControllerOptions& options, const OrderKDiagram& diagram,
                            const coverage::Evaluation& evaluation, const Density& phi_t,
                            const CostFunction& cost, const DensityOverTime& density, double t,
                            double rel_tol);

}  // namespace hovcov::control
