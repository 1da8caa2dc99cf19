// TSID's weighted formulation of bench_wbc's standing problem. TSID has no strict hierarchy:
// the CoM and base-orientation tasks are weighted costs in one QP, the equations of motion,
// the rigid contacts, the friction pyramids and the torque limits are its hard constraints
// (what our priority 0 holds), and a small force regularisation stands in for our priority 2.
#include "bench_wbc_tsid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "../src/wbc/pinocchio_robot.h"
#include "tsid/contacts/contact-point.hpp"
#include "tsid/formulations/inverse-dynamics-formulation-acc-force.hpp"
#include "tsid/robots/robot-wrapper.hpp"
#include "tsid/solvers/solver-HQP-eiquadprog-fast.hpp"
#include "tsid/tasks/task-actuation-bounds.hpp"
#include "tsid/tasks/task-com-equality.hpp"
#include "tsid/tasks/task-se3-equality.hpp"
#include "tsid/trajectories/trajectory-base.hpp"

namespace sf::host::bench {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kTaskWeight = 1.0;                  // CoM and base orientation, same level
constexpr double kForceRegularisationWeight = 1e-5;  // TSID's customary value
constexpr double kMaxNormalForceN = 1000.0;          // ~2 robot weights per foot: never active
constexpr double kBalanceToleranceRel = 1e-6;        // of m g: Newton's law, exact up to round-off
constexpr double kWeightToleranceRel = 0.01;         // of m g, at rest in the nominal stance
constexpr char kBaseFrame[] = "base";                // URDF base link

Eigen::VectorXd constant(int n, double value) { return Eigen::VectorXd::Constant(n, value); }

}  // namespace

// The whole TSID problem; members in construction order (the tasks refer to the robot).
struct TsidBench::Problem {
  tsid::robots::RobotWrapper robot;
  tsid::InverseDynamicsFormulationAccForce formulation;
  tsid::tasks::TaskComEquality com_task;
  tsid::tasks::TaskSE3Equality base_task;
  tsid::tasks::TaskActuationBounds torque_bounds;
  std::vector<std::unique_ptr<tsid::contacts::ContactPoint>> contacts;
  tsid::solvers::SolverHQuadProgFast solver{"eiquadprog-fast"};
  TsidQpSize size;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kNq), v = Eigen::VectorXd::Zero(kNv);  // TSID's types

  Problem(const RobotParams &params, const WbcSettings &settings, const Scenario &sc)
      : robot(build_pinocchio_robot(params), tsid::robots::RobotWrapper::FLOATING_BASE_SYSTEM),
        formulation("tsid", robot),
        com_task("com", robot),
        base_task("base_orientation", robot, require_frame(robot, kBaseFrame)),
        torque_bounds("torque_limits", robot) {
    const Eigen::VectorXd q0 = sc.q0, v0 = Eigen::VectorXd::Zero(robot.nv());
    formulation.computeProblemData(0.0, q0, v0);  // kinematics at q0 for the references

    com_task.Kp(constant(3, settings.com.kp));
    com_task.Kd(constant(3, settings.com.kd));
    tsid::trajectories::TrajectorySample com_ref(3);
    com_ref.setValue(sc.ref.com_pos_w);
    com_ref.setDerivative(sc.ref.com_vel_w);
    com_ref.setSecondDerivative(sc.ref.com_acc_w);
    com_task.setReference(com_ref);
    formulation.addMotionTask(com_task, kTaskWeight, 1);

    Eigen::VectorXd angular_only(6);
    angular_only << 0, 0, 0, 1, 1, 1;
    base_task.setMask(angular_only);
    base_task.useLocalFrame(false);  // gains and errors in W, as our base task
    base_task.Kp(constant(6, settings.base_angular.kp));
    base_task.Kd(constant(6, settings.base_angular.kd));
    pinocchio::SE3 base_ref = robot.framePosition(formulation.data(), robot.model().getFrameId(kBaseFrame));
    base_ref.rotation(sc.ref.base_quat_wb.toRotationMatrix());
    base_task.setReference(base_ref);
    formulation.addMotionTask(base_task, kTaskWeight, 1);

    const Eigen::VectorXd tau_max = constant(robot.na(), settings.torque_limit_nm);
    torque_bounds.setBounds(-tau_max, tau_max);
    formulation.addActuationTask(torque_bounds, kTaskWeight, 0);

    for (int leg = 0; leg < kNumLegs; ++leg) {
      const std::string frame = ankle_frame_name(leg);
      auto c = std::make_unique<tsid::contacts::ContactPoint>("contact_" + frame, robot, frame,
                                                              sc.contacts.sensed_normal_w[static_cast<size_t>(leg)],
                                                              settings.mu, settings.lambda_min_n, kMaxNormalForceN);
      // Rigid contact as in our priority 0: J a + J̇ v = 0, no position feedback.
      c->Kp(Eigen::VectorXd::Zero(3));
      c->Kd(Eigen::VectorXd::Zero(3));
      c->useLocalFrame(false);
      c->setReference(robot.framePosition(formulation.data(), robot.model().getFrameId(frame)));
      formulation.addRigidContact(*c, kForceRegularisationWeight);
      contacts.push_back(std::move(c));
    }
    solver.resize(formulation.nVar(), formulation.nEq(), formulation.nIn());
    size = {static_cast<int>(formulation.nVar()), static_cast<int>(formulation.nEq()),
            static_cast<int>(formulation.nIn())};
  }

  static std::string require_frame(const tsid::robots::RobotWrapper &r, const std::string &name) {
    if (!r.model().existFrame(name)) throw ConfigError("TSID benchmark: the URDF lacks frame " + name);
    return name;
  }

  // Newton's law on the solution, sum of contact forces = m (a_com - g), and the plain
  // "the feet carry the robot": vertical sum against m g. Both relative to m g; TSID's
  // ContactPoint forces are in W.
  void check_forces(const tsid::solvers::HQPOutput &sol, double &balance_error_rel, double &weight_deviation_rel) {
    const Eigen::VectorXd &qdd = formulation.getAccelerations(sol);
    Eigen::Vector3d sum_f = Eigen::Vector3d::Zero();
    for (const auto &c : contacts) sum_f += formulation.getContactForces(c->name(), sol);
    const double m = mass_kg();
    const Eigen::Vector3d g = robot.model().gravity.linear();
    // J_com qdd + drift from the wrapper's own terms (TaskComEquality::getAcceleration in
    // TSID 1.10 returns J qdd - drift, so it is not used here).
    const pinocchio::Data &d = formulation.data();
    const Eigen::Vector3d a_com = robot.Jcom(d) * qdd + robot.com_acc(d);
    balance_error_rel = (sum_f - m * (a_com - g)).norm() / (m * g.norm());
    weight_deviation_rel = std::abs(sum_f.z() - m * g.norm()) / (m * g.norm());
  }

  double mass_kg() const {
    double m = 0.0;
    for (const auto &inertia : robot.model().inertias) m += inertia.mass();  // universe: 0
    return m;
  }
};

TsidBench::TsidBench(const RobotParams &params, const WbcSettings &settings, const Scenario &sc)
    : p_(std::make_unique<Problem>(params, settings, sc)), states_(sc.q0) {
  run_.qp = p_->size;
  // At rest in the nominal stance every task is met with zero acceleration: the feet must
  // carry exactly the weight. (Under the state noise the CoM PD asks for up to ~0.4 g, so
  // the per-tick check is Newton's law instead.)
  const Eigen::VectorXd q0 = sc.q0, v0 = Eigen::VectorXd::Zero(kNv);
  const tsid::solvers::HQPOutput &sol = p_->solver.solve(p_->formulation.computeProblemData(0.0, q0, v0));
  double err = 0.0, dev = 0.0;
  if (sol.status == tsid::solvers::HQP_STATUS_OPTIMAL) p_->check_forces(sol, err, dev);
  run_.rest_weight_deviation_rel = dev;
  if (sol.status != tsid::solvers::HQP_STATUS_OPTIMAL || !(dev < kWeightToleranceRel)) {
    ++run_.failures;
    run_.first_failure = "at rest: status " + std::to_string(static_cast<int>(sol.status)) +
                         ", vertical contact force off the weight by " + std::to_string(dev) + " m g";
  }
  for (int i = 0; i < kWarmupTicks; ++i) tick(false);
}

TsidBench::~TsidBench() = default;

void TsidBench::run(int ticks) {
  run_.tick_us.reserve(run_.tick_us.size() + static_cast<size_t>(ticks));
  for (int i = 0; i < ticks; ++i) tick(true);
}

bool TsidBench::tick(bool timed) {
  Problem &p = *p_;
  VectorQ q;
  VectorV v;
  states_.next(q, v);
  p.q = q;
  p.v = v;
  const auto t0 = Clock::now();
  const tsid::solvers::HQPData &data = p.formulation.computeProblemData(0.0, p.q, p.v);
  const tsid::solvers::HQPOutput &sol = p.solver.solve(data);
  const auto t1 = Clock::now();
  // Checked on every tick, warm-up included: a wrong answer fast is not a result.
  std::string failure;
  if (sol.status != tsid::solvers::HQP_STATUS_OPTIMAL) {
    failure = "solver status " + std::to_string(static_cast<int>(sol.status));
  } else {
    double err = 0.0, dev = 0.0;
    p.check_forces(sol, err, dev);
    run_.max_balance_error_rel = std::max(run_.max_balance_error_rel, err);
    run_.max_weight_deviation_rel = std::max(run_.max_weight_deviation_rel, dev);
    if (!(err < kBalanceToleranceRel)) {
      failure = "contact forces off m (a_com - g) by " + std::to_string(err) + " m g";
    }
  }
  if (!failure.empty()) {
    ++run_.failures;
    if (run_.first_failure.empty()) {
      run_.first_failure = "state " + std::to_string(run_.ticks_stepped) + ": " + failure;
    }
  }
  ++run_.ticks_stepped;
  if (timed) run_.tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  return failure.empty();
}

}  // namespace sf::host::bench
