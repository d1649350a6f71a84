// The batch run's channels: the accessors of the channel catalogue
// (measurement/include/deckhand/measurement/channel_catalogue.hpp) compiled against the model.
// A channel's value at one output time is a function of the state vector x
// (state_layout.hpp) and the model outputs at (t, x); units as the catalogue's (deg, not rad).
#pragma once

#include <cstddef>

#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/sim_core/model/helicopter_model.hpp"

namespace deckhand::sim_core {

// The catalogue's drive for a run's drive mode.
measurement::Drive catalogue_drive(DriveMode drive);

// The value of catalogue channel `index` (into measurement::kChannels) at state x with outputs o.
double channel_value(std::size_t index, const double* x, const ModelOutputs& o);

}  // namespace deckhand::sim_core
