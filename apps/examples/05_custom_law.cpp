// SPDX-License-Identifier: GPL-3.0-or-later
// Example 05: a control law of your own, and robots that are not points.
//
// Shows: control::VelocityLaw, the interface every law implements (velocity_law.hpp). A law gets
// t, the positions, the diagram and the coverage evaluation at that state (and the agents'
// headings or velocities) and returns one command per agent. `GradientDescent` below is the
// gradient law written by hand, dp_i/dt = -kappa dH/dp_i; `simulate` calls it through the same
// path as the built-in law.
// Checks: (1) its trajectory equals the built-in gradient law's to the last bit, at every step;
// (2) a law of one's own that the library does not have (the centroid law slowed near the
// target, a "soft arrival") lowers H; (3) the same hand-written law drives unicycles
// (agents.dynamics, point-ahead feedback): every step's velocity lies along the heading and
// inside the speed limit. Exit status 1 if a check fails.
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include <hovcov/hovcov.hpp>

namespace {

using namespace hovcov;

// dp_i/dt = -kappa dH/dp_i: the built-in gradient law, written as a user would.
class GradientDescent final : public control::VelocityLaw {
 public:
  explicit GradientDescent(double kappa) : kappa_(kappa) {}
  Points velocities(const control::LawInput& in) const override {
    Points v(in.positions.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = -kappa_ * in.evaluation.gradient[i];
    return v;
  }

 private:
  double kappa_;
};

// Towards C_W at gain K, the speed capped at vmax and scaled down within radius r of C_W.
class SoftArrival final : public control::VelocityLaw {
 public:
  SoftArrival(double K, double vmax, double r) : K_(K), vmax_(vmax), r_(r) {}
  Points velocities(const control::LawInput& in) const override {
    Points v(in.positions.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 e = in.evaluation.centroid_W[i] - in.positions[i];
      const double d = e.norm();
      v[i] = d == 0.0 ? Vec2::Zero() : Vec2(std::min(K_ * d, vmax_ * std::min(1.0, d / r_)) * e / d);
    }
    return v;
  }

 private:
  double K_, vmax_, r_;
};

struct Run {
  std::vector<Points> positions;
  std::vector<double> H;
  control::SimulationResult result;
};

Run record_run(const control::Problem& problem, const Points& start, const control::IntegratorOptions& in,
             const std::function<void(const control::StepState&)>& also = {}) {
  Run run;
  run.result = control::simulate(problem, start, in, {}, [&](const control::StepState& s) {
    run.positions.push_back(s.positions);
    run.H.push_back(s.H);
    if (also) also(s);
    return true;
  });
  return run;
}

}  // namespace

int main() {
  const UniformDensity phi;
  const SumSqCost f;
  control::Problem builtin{ConvexPolygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}), 2, &phi, &f,
                           control::ControllerOptions{}};
  builtin.controller.gain = 1.5;
  Points start;
  for (int i = 0; i < 12; ++i) start.emplace_back(0.1 + 0.07 * (i % 4) + 0.01 * i, 0.1 + 0.06 * (i / 4));
  control::IntegratorOptions in;
  in.dt = 0.05;
  in.t_end = 5.0;

  const Run reference = record_run(builtin, start, in);
  const GradientDescent mine(1.5);
  control::Problem custom = builtin;
  custom.law = &mine;
  const Run ours = record_run(custom, start, in);
  bool same = reference.positions.size() == ours.positions.size();
  for (std::size_t s = 0; same && s < ours.positions.size(); ++s) {
    same = ours.H[s] == reference.H[s];
    for (std::size_t i = 0; same && i < start.size(); ++i) same = ours.positions[s][i] == reference.positions[s][i];
  }
  std::printf("hand-written gradient law: %zu steps, H %.12f -> %.12f; bit-identical to the built-in: %s\n",
              ours.positions.size(), ours.result.H_initial, ours.result.H_final, same ? "yes" : "no");

  const SoftArrival soft(2.0, 0.3, 0.05);
  control::Problem arrival = builtin;
  arrival.law = &soft;
  const Run soft_run = record_run(arrival, start, in);
  const bool lowers = soft_run.result.H_final < 0.5 * soft_run.result.H_initial;
  std::printf("soft-arrival centroid law: H %.6f -> %.6f\n", soft_run.result.H_initial, soft_run.result.H_final);

  control::Problem robots = custom;
  robots.dynamics.model = control::AgentModel::unicycle;
  robots.dynamics.max_speed = 0.2;
  robots.dynamics.max_turn_rate = 2.0;
  robots.dynamics.initial_headings = {0.7};
  double worst_off_heading = 0.0, fastest = 0.0;
  const Run unicycles = record_run(robots, start, in, [&](const control::StepState& s) {
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      const double theta = (*s.headings)[i];
      const Vec2& v = s.velocities[i];
      worst_off_heading = std::max(worst_off_heading, std::abs(-std::sin(theta) * v.x() + std::cos(theta) * v.y()));
      fastest = std::max(fastest, v.norm());
    }
  });
  const bool along = worst_off_heading <= 1e-15 && fastest <= 0.2 * (1 + 1e-15);
  std::printf("unicycles: H %.6f -> %.6f, largest sideways speed %.2e, largest speed %.6f (limit 0.2)\n",
              unicycles.result.H_initial, unicycles.result.H_final, worst_off_heading, fastest);

  const bool ok = same && lowers && along && unicycles.result.H_final < unicycles.result.H_initial;
  std::printf("%s\n", ok ? "checks passed" : "CHECK FAILED");
  return ok ? 0 : 1;
}
