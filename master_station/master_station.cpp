#include "master_station.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "teleop/bilateral/ee_wrench.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/station/message_conversions.hpp"
#include "teleop/station/rate_loop.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace teleop::master {

MasterStation::MasterStation(const config::MasterStationConfig& master_config,
                             const config::RobotConfig& robot, std::unique_ptr<MasterDriver> driver,
                             const transport::TransportConfig& transport_config,
                             const std::string& station_name, const std::string& state_dir, bool exit_at_end)
    : name_(station_name),
      config_(master_config),
      joint_count_(robot.model.jointCount()),
      driver_(std::move(driver)),
      exit_at_end_(exit_at_end),
      participant_(transport_config),
      started_ns_(transport::wallClockNs()),
      operator_(participant_, state_dir, station_name,
                {started_ns_, false, master_config.max_clock_skew.count()}),
      joint_pub_(participant_, transport::topics::kMasterJointState),
      status_pub_(participant_, station_name, master_config.status_rate_hz),
      q_(robot.initial_q),
      qdot_(kin::JointVector::Zero(robot.initial_q.size())),
      model_(robot.model),
      data_(model_),
      jacobian_base_(6, model_.jointCount()),
      tau_(kin::JointVector::Zero(model_.jointCount())),
      // A force sample is judged by its slave measurement time; a silent stream ends the writer.
      force_guard_({master_config.force_feedback.max_age.count(),
                    master_config.force_feedback.max_skew.count(),
                    master_config.force_feedback.max_age.count()}),
      force_gate_(master_config.force_feedback.gate()),
      force_limiter_(master_config.force_feedback.limits()),
      master_port_(master_config.force_feedback.passivityParams()) {
  joint_msg_.station_id(name_);
  if (config_.force_feedback.enabled) {
    if (!driver_->displaysForce()) {
      throw std::runtime_error("force_feedback.enabled, but the master driver (" + config_.driver +
                               ") displays no force: its plugin declares no effort mode (docs/drivers.md)");
    }
    force_sub_.emplace(participant_, transport::topics::kMasterForce);
    spdlog::info("master '{}': force feedback on: at most {} N, {} N/s, samples at most {} s old", name_,
                 config_.force_feedback.max_force, config_.force_feedback.max_rate,
                 config::toSeconds(config_.force_feedback.max_age));
  }
  if (operator_.latchedAtStart()) spdlog::warn("master '{}': {}", name_, operator_.startLatchNote());
  spdlog::info("master '{}': robot '{}' ({} joints), driver {}, {} Hz, domain {}, prefix '{}'", name_,
               robot.model.name(), joint_count_, config_.driver, config_.rate_hz,
               participant_.config().domain_id, participant_.config().topic_prefix);
}

void MasterStation::onEstop() {
  if (core_.onEstop()) spdlog::warn("master '{}': e-stop latched ({})", name_, operator_.statePath());
}

void MasterStation::onReset() { core_.onReset(); }

station::CommandReply MasterStation::onCommand(const msg::OperatorCommand& command) {
  // With force feedback a clutch-out ends the force on the operator's hand at once.
  if (command.kind() == msg::OPERATOR_DISENGAGE && force_sub_) {
    core_.onDisengage();
    return {};
  }
  if (command.kind() != msg::OPERATOR_ENGAGE) return {msg::COMMAND_NO_EFFECT, ""};
  switch (core_.onEngage()) {
    case MasterCore::EngageOutcome::kRefusedEstopped:
      return {msg::COMMAND_REFUSED, "e-stopped: RESET first"};
    case MasterCore::EngageOutcome::kStartDriver:
      driver_->start(transport::wallClockNs());
      spdlog::info("master '{}': engaged, driver started", name_);
      break;
    case MasterCore::EngageOutcome::kAlreadyEngaged:
      break;
  }
  return {};
}

namespace {

msg::StationState toMessage(MasterCore::State state) {
  switch (state) {
    case MasterCore::State::kEstopped:
      return msg::STATION_ESTOPPED;
    case MasterCore::State::kEngaged:
      return msg::STATION_ENGAGED;
    case MasterCore::State::kIdle:
      break;
  }
  return msg::STATION_IDLE;
}

}  // namespace

bool MasterStation::displayForce(std::int64_t now_ns, double dt) {
  while (force_sub_->take(force_msg_, force_origin_)) {
    Eigen::Vector3d force, torque;
    const bool valid = station::wrenchFromMessage(force_msg_, force, torque);
    const station::SampleVerdict verdict = force_guard_.check(
        {force_msg_.sequence_number(), force_msg_.measured_time_ns(), force_msg_.publish_time_ns()},
        force_origin_, now_ns,
        valid && std::isfinite(force_msg_.energy_in_j()) && std::isfinite(force_msg_.power_scale()) &&
            force_msg_.power_scale() >= 0.0);
    if (!station::isAccepted(verdict)) continue;
    // A new mapper's (or slave's) energies count from their start: the port starts again.
    if (verdict == station::SampleVerdict::kNewWriter)
      master_port_ = bilateral::PassivityPort(config_.force_feedback.passivityParams());
    force_desired_ = force;
    force_measured_ns_ = force_msg_.measured_time_ns();
    slave_energy_in_ = force_msg_.energy_in_j();
    power_scale_ = force_msg_.power_scale();
  }
  gate_state_ = force_gate_.check(now_ns, force_measured_ns_, core_.forceMayReach(), core_.estopped());
  const Eigen::Vector3d bounded = bilateral::gatedForce(force_limiter_, gate_state_, force_desired_, dt);
  kin::forwardKinematics(model_, q_, data_);
  kin::jacobianBase(model_, data_, jacobian_base_);
  // The passivity controller damps the force by what keeps the master port's output within the
  // slave's input, in the slave's units (the velocity scaled by C / force_scale); the bound holds after it.
  const Eigen::Vector3d v_scaled = power_scale_ * (jacobian_base_.topRows<3>() * qdot_);
  Eigen::Vector3d force = master_port_.passForce(bounded, v_scaled, slave_energy_in_, dt);
  if (gate_state_ != bilateral::ForceGateState::kPassing) force.setZero();
  if (force.norm() > config_.force_feedback.max_force)
    force *= config_.force_feedback.max_force / force.norm();
  if (gate_state_ == bilateral::ForceGateState::kPassing) {
    ++force_cycles_passing_;
  } else {
    ++force_cycles_zeroed_;
  }
  force_displayed_max_ = std::max(force_displayed_max_, force.norm());
  bilateral::jointEffortsForForce(jacobian_base_, force, tau_);
  return driver_->displayEffort(tau_, dt);
}

std::string MasterStation::forceSummary() const {
  return fmt::format(
      "force gate {}, cycles displayed {}, zeroed {}, largest {:.2f} N, "
      "channel energy in {:.4f} J / out {:.4f} J, dissipated {:.4f} J, largest excess not removed {:.4f} J, "
      "samples refused {}",
      bilateral::toString(gate_state_), force_cycles_passing_, force_cycles_zeroed_, force_displayed_max_,
      master_port_.energyIn(), master_port_.energyOut(), master_port_.dissipated(), master_port_.unremoved(),
      force_guard_.counters().rejected + force_guard_.counters().stale + force_guard_.counters().future +
          force_guard_.counters().second_writer);
}

int MasterStation::run() {
  station::RateLoop loop(config_.rate_hz, &stop_);
  // An e-stop latched before this start is in force before the first report says anything.
  operator_.poll(*this, transport::wallClockNs());
  status_pub_.status().state(toMessage(core_.state()));
  operator_.fillStatus(status_pub_.status());
  status_pub_.publishIfDue(transport::wallClockNs(), true);
  while (loop.waitNext()) {
    const std::int64_t now_ns = transport::wallClockNs();
    operator_.poll(*this, now_ns);
    bool new_fault = false;
    if (driver_->read(now_ns, q_, qdot_)) {
      joint_msg_.sequence_number(++sequence_);
      joint_msg_.source_time_ns(now_ns);  // this sample is the source every later one derives from
      joint_msg_.publish_time_ns(now_ns);
      station::toMessage(q_, &qdot_, joint_msg_);
      joint_msg_.energy_in_j(master_port_.energyIn());
      if (!joint_pub_.write(joint_msg_)) ++write_failures_;
      // The force before the next step: a sim device takes it into the step it computes now.
      if (force_sub_) {
        const bilateral::ForceGateState was = gate_state_;
        if (!displayForce(now_ns, 1.0 / config_.rate_hz) && driver_fault_.empty()) {
          driver_fault_ = "driver fault: " + driver_->faultText();
          spdlog::error("master '{}': {}: the force display failed", name_, driver_fault_);
          new_fault = true;
        }
        // Said when the force starts or stops reaching the operator, not per cycle.
        if ((was == bilateral::ForceGateState::kPassing) !=
            (gate_state_ == bilateral::ForceGateState::kPassing))
          spdlog::info("master '{}': force feedback {}", name_, bilateral::toString(gate_state_));
      }
      driver_->prepareNext();
    } else if (driver_fault_.empty()) {
      // No sample: nothing is published, and the mapper's master timeout holds the slave. Said
      // once (the fault path), and in every Status from now on.
      driver_fault_ = "driver fault: " + driver_->faultText();
      spdlog::error("master '{}': {}: publishing nothing more", name_, driver_fault_);
      new_fault = true;
    }
    const bool done = exit_at_end_ && driver_->finished();
    // An acknowledged operator command (teleopctl waits for it) and a new driver fault are
    // reported at once.
    const bool force = operator_.takeReplied() || done || new_fault;
    if (force || status_pub_.due(now_ns)) {
      status_pub_.status().state(toMessage(core_.state()));
      operator_.fillStatus(status_pub_.status());
      if (force_sub_ && force) status_pub_.setMessage(forceSummary());
      if (done) status_pub_.setMessage("scenario complete");
      if (!driver_fault_.empty()) status_pub_.setMessage(driver_fault_);
      status_pub_.publishIfDue(now_ns, force);
    }
    if (done) {
      spdlog::info("master '{}': driver finished", name_);
      break;
    }
  }
  spdlog::info(
      "master '{}': stopped after {} cycles ({} overruns), {} samples published, {} write failures, "
      "{} e-stop state file failures",
      name_, loop.cycles(), loop.overruns(), sequence_, write_failures_, operator_.persistFailures());
  if (force_sub_) spdlog::info("master '{}': {}", name_, forceSummary());
  return 0;
}

}  // namespace teleop::master
