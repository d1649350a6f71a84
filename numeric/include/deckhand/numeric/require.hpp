// Argument checks of parameter sets at load or construction time.
#pragma once

namespace deckhand::numeric {

// Throws std::invalid_argument "<context>: <field> must be positive and finite, got <value>"
// unless value > 0 and finite (NaN fails).
void require_positive(double value, const char* context, const char* field);

}  // namespace deckhand::numeric
