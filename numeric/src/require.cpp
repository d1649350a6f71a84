#include "deckhand/numeric/require.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace deckhand::numeric {

void require_positive(double value, const char* context, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(context) + ": " + field + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

}  // namespace deckhand::numeric
