#pragma once

namespace teleop::master {

/// The master station's rules, pure (no DDS, no config, no message types): an ENGAGE starts an
/// autonomous driver's motion once, and is refused while an e-stop is latched; RESET clears the
/// latch. The e-stop does not stop the master arm (a human's arm, or the sim standing in for
/// one): it stops the slave; the master only reports it. The shell (MasterStation) maps the
/// outcomes onto Status and command replies.
class MasterCore {
 public:
  enum class State { kIdle, kEngaged, kEstopped };
  enum class EngageOutcome {
    kStartDriver,      ///< the first ENGAGE: the shell starts the driver's motion
    kAlreadyEngaged,   ///< nothing to do
    kRefusedEstopped,  ///< e-stopped: RESET first
  };

  /// An e-stop latched (or still latched); true the first time, for the shell's log line.
  bool onEstop() {
    const bool newly = !estopped_;
    estopped_ = true;
    return newly;
  }
  void onReset() { estopped_ = false; }
  EngageOutcome onEngage() {
    if (estopped_) return EngageOutcome::kRefusedEstopped;
    clutched_in_ = true;
    if (engaged_) return EngageOutcome::kAlreadyEngaged;
    engaged_ = true;
    return EngageOutcome::kStartDriver;
  }
  /// The operator clutched out: the master goes on (it is the operator's arm), but no force
  /// reaches the hand until the next ENGAGE.
  void onDisengage() { clutched_in_ = false; }
  /// Force feedback may reach the operator: engaged, clutched in, not e-stopped.
  bool forceMayReach() const { return engaged_ && clutched_in_ && !estopped_; }

  /// What Status reports: an e-stop first, then engaged, else idle.
  State state() const { return estopped_ ? State::kEstopped : engaged_ ? State::kEngaged : State::kIdle; }
  bool estopped() const { return estopped_; }

 private:
  bool engaged_ = false;
  bool clutched_in_ = false;
  bool estopped_ = false;
};

}  // namespace teleop::master
