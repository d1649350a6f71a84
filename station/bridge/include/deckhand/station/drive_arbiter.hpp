// DriveArbiter: who drives the RSD carriage from the station, and what the station commands.
// One controller at a time: a browser session takes control (refused while another holds it)
// and keeps it until it releases it or disconnects. Dead-man: the holder's browser sends a
// Drive message while a key or stick is held (about 30 Hz); when none has come for
// deadman_s the command falls back to zero and hold (release = hold). The emergency stop
// may be pressed by any session, is latched and overrides everything until cleared.
// Output: whether the station writes RsdCommand at all (only while a session holds control
// or the emergency stop is latched: otherwise another controller, e.g. rsd_controller,
// may command) and the command (deck axes, m/s). Times are one caller clock in seconds.
// Pure, no allocation after construction except the holder's name.
#pragma once

#include <cstdint>
#include <string>

#include "deckhand/station/browser_command.hpp"

namespace deckhand::station {

struct DriveOutput {
  bool active = false;        // the station writes RsdCommand
  double vx_mps = 0.0;        // deck axes
  double vy_mps = 0.0;
  bool hold = true;
  bool emergency_stop = false;
  bool tail_wheel_lock = false;
  bool deadman_tripped = false;  // holding because the holder's input went silent
};

class DriveArbiter {
 public:
  explicit DriveArbiter(double deadman_s = 0.5) : deadman_s_(deadman_s) {}

  // false (and nothing changes) when another session holds control.
  bool take(std::uint64_t session, const std::string& name, double t_s);
  // Release by the holder or its disconnect; ignored for other sessions.
  void release(std::uint64_t session);
  // false when `session` does not hold control (the drive is not applied).
  bool drive(std::uint64_t session, const Drive& d, double t_s);
  void emergency_stop(bool on) { estop_ = on; }

  DriveOutput command(double t_s) const;

  bool held() const { return holder_ != 0; }
  std::uint64_t holder() const { return holder_; }
  const std::string& holder_name() const { return holder_name_; }
  bool estop() const { return estop_; }

 private:
  double deadman_s_;
  std::uint64_t holder_ = 0;  // 0: nobody
  std::string holder_name_;
  Drive last_;
  double last_drive_s_ = -1e300;
  bool tail_lock_ = false;
  bool estop_ = false;
};

}  // namespace deckhand::station
