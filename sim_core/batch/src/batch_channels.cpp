#include "deckhand/sim_core/batch/batch_channels.hpp"

#include <array>

#include "deckhand/sim_core/model/planar.hpp"
#include "deckhand/sim_core/model/state_layout.hpp"

namespace deckhand::sim_core {
namespace {

using Accessor = double (*)(const double* x, const ModelOutputs& o);

// One accessor per catalogue line, in catalogue order (the catalogue's last argument).
#define DECKHAND_CHANNEL_ACCESSOR(name, unit, role, angle, scope, range, batch, accessor) \
  [](const double* x, const ModelOutputs& o) -> double {                                  \
    static_cast<void>(x);                                                                 \
    static_cast<void>(o);                                                                 \
    return accessor;                                                                      \
  },
constexpr std::array<Accessor, measurement::kChannelCount> kAccessors = {
    DECKHAND_CHANNEL_CATALOGUE(DECKHAND_CHANNEL_ACCESSOR)};
#undef DECKHAND_CHANNEL_ACCESSOR

}  // namespace

measurement::Drive catalogue_drive(DriveMode drive) {
  return drive == DriveMode::kCommand ? measurement::Drive::kCommand : measurement::Drive::kClaw;
}

double channel_value(std::size_t index, const double* x, const ModelOutputs& o) { return kAccessors[index](x, o); }

}  // namespace deckhand::sim_core
