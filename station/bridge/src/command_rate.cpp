#include "deckhand/station/command_rate.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace deckhand::station {

double command_rate_hz(double requested_hz, double deadline_s, const std::string& profile) {
  if (!std::isfinite(requested_hz) || requested_hz < 0.0) {
    std::ostringstream os;
    os << "station: command_hz " << requested_hz << " is not a rate (0 derives it from the RsdCommand deadline of profile "
       << profile << ")";
    throw std::runtime_error(os.str());
  }
  if (std::isnan(deadline_s) || deadline_s <= 0.0) {
    std::ostringstream os;
    os << "station: profile " << profile << " offers an RsdCommand deadline of " << deadline_s << " s";
    throw std::runtime_error(os.str());
  }
  if (std::isinf(deadline_s)) return requested_hz > 0.0 ? requested_hz : kNoDeadlineCommandHz;
  if (requested_hz == 0.0) return 2.0 / deadline_s;
  if (1.0 / requested_hz >= deadline_s) {
    std::ostringstream os;
    os << "station: command_hz " << requested_hz << " Hz cannot meet the RsdCommand deadline of " << deadline_s
       << " s that profile " << profile << " offers (it needs more than " << 1.0 / deadline_s << " Hz)";
    throw std::runtime_error(os.str());
  }
  return requested_hz;
}

}  // namespace deckhand::station
