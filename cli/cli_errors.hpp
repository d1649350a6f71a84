// Exit codes of the deckhand tool and the error a command throws when its result must not
// be trusted. main() maps every exception to one of these codes and a message naming the
// place; texts of internal (standard-library) exceptions never reach the user.
//   0  success
//   1  input refused: a file, an option or a combination of them (file:line: key: why)
//   2  the computation ran but its result is not trustworthy: a failed or ill-conditioned
//      fit, a run that stopped, metrics from too few samples or non-finite, a model without
//      values where the measurement has them; nothing is written
//   3  internal error or out of memory: nothing is written
//   105..  command-line syntax (CLI11: unknown option, missing value, failed validator)
#pragma once

#include <stdexcept>
#include <string>

namespace deckhand::cli {

constexpr int kExitInputRefused = 1;
constexpr int kExitNotTrustworthy = 2;
constexpr int kExitInternal = 3;

// The result exists but must not be reported as an answer (exit code 2).
class NotTrustworthy : public std::runtime_error {
 public:
  explicit NotTrustworthy(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace deckhand::cli
