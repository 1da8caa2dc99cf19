// The control loop allocates nothing: model terms, plane fit, drift correction, all three
// HQP levels and the torques, in both modes, with contact-set changes and the slack phase.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.h"
#include "sf/host/wbc.h"

namespace sf::host {
namespace {

using test::alloc_count;
using test::AllocScope;

TEST(NoAlloc, CounterSeesAllocations) {
  // The counter itself works (else the zero below would prove nothing).
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    std::vector<double> v(100);
    v[0] = 1.0;
    Eigen::MatrixXd m = Eigen::MatrixXd::Random(40, 40);
    EXPECT_NE(m(0, 0), 2.0);
  }
  EXPECT_GE(alloc_count() - before, 2u);
}

TEST(NoAlloc, ControlTickAllocatesNothing) {
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  WbcSettings s;
  WholeBodyController wbc(model, s);
  DriftCorrector drift;
  const VectorQ q0 = model.standing_configuration(0.6, -1.2);
  model.update(q0, VectorV::Zero());
  WbcReference ref;
  ref.com_pos_w = model.com_w();
  ref.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  for (int leg = 0; leg < kNumLegs; ++leg) ref.foot_pos_w[leg] = model.leg(leg).ankle_pos_w;
  ContactInput ci;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ci.sensed_normal_w[leg] = Eigen::Vector3d(0.0, leg % 2 ? 0.3 : -0.5, 1.0).normalized();
    ci.sensed_normal_valid[leg] = true;
  }
  WbcOutput out;
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  ASSERT_TRUE(wbc.update(q0, VectorV::Zero(), ci, ref, out));  // warm-up outside the scope

  int solved = 0, slack_phases = 0;
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    for (int tick = 0; tick < 400; ++tick) {
      VectorQ q = q0;
      VectorV v;
      for (int i = 0; i < kNv; ++i) v(i) = 0.2 * g(rng);
      for (int i = 7; i < kNq; ++i) q(i) += 0.02 * g(rng);
      wbc.set_mode(tick % 100 < 50 ? ControllerMode::kTerrainAware : ControllerMode::kStandard);
      ci.in_contact = {true, true, true, tick % 40 >= 20 ? false : true};
      ref.com_acc_w.z() = tick % 7 == 0 ? -30.0 : 0.0;  // an infeasible ask now and then
      const Eigen::Quaterniond q_ws(model.leg(0).r_ws);
      const DriftResult dr = drift.update(q_ws, q_ws);
      solved += wbc.update(q, v, ci, ref, out) ? 1 : 0;
      slack_phases += wbc.hqp().report(0).phase == HqpPhase::kSlack ||
                      wbc.hqp().report(1).phase == HqpPhase::kSlack;
      EXPECT_TRUE(dr.q_wf.coeffs().allFinite());
    }
  }
  EXPECT_EQ(alloc_count() - before, 0u) << "heap allocations in the control loop";
  EXPECT_EQ(solved, 400);
  EXPECT_GT(slack_phases, 0) << "the slack phase was exercised too";
}

}  // namespace
}  // namespace sf::host
