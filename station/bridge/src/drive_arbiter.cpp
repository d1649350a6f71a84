#include "deckhand/station/drive_arbiter.hpp"

namespace deckhand::station {

bool DriveArbiter::take(std::uint64_t session, const std::string& name, double t_s) {
  if (session == 0) return false;
  if (holder_ != 0 && holder_ != session) return false;
  if (holder_ != session) {
    last_ = Drive{};
    last_drive_s_ = t_s;
    tail_lock_ = false;
  }
  holder_ = session;
  holder_name_ = name;
  return true;
}

void DriveArbiter::release(std::uint64_t session) {
  if (session != holder_ || holder_ == 0) return;
  holder_ = 0;
  holder_name_.clear();
  last_ = Drive{};
  tail_lock_ = false;
}

bool DriveArbiter::drive(std::uint64_t session, const Drive& d, double t_s) {
  if (holder_ == 0 || session != holder_) return false;
  last_ = d;
  tail_lock_ = d.tail_wheel_lock;
  last_drive_s_ = t_s;
  return true;
}

DriveOutput DriveArbiter::command(double t_s) const {
  DriveOutput o;
  o.active = holder_ != 0 || estop_;
  o.emergency_stop = estop_;
  o.tail_wheel_lock = holder_ != 0 && tail_lock_;
  if (estop_ || holder_ == 0) return o;  // zero and hold
  if (t_s - last_drive_s_ > deadman_s_) {
    o.deadman_tripped = last_.vx_mps != 0.0 || last_.vy_mps != 0.0;
    return o;
  }
  o.vx_mps = last_.vx_mps;
  o.vy_mps = last_.vy_mps;
  o.hold = o.vx_mps == 0.0 && o.vy_mps == 0.0;
  return o;
}

}  // namespace deckhand::station
