// The JSON the station sends browsers (station/README.md, "Protocol"): pure translation of
// the DDS samples the station reads. Units SI with the unit in the key, deck axes D (x forward,
// y starboard), body axes B, wheel axes W as in docs/conventions.md; angles in radians.
// Wheels in the order of the IDL: 0 left main, 1 right main, 2 tail.
#pragma once

#include <nlohmann/json.hpp>

#include "deckhand_idl/deckhand.h"

namespace deckhand::station {

nlohmann::json to_json(const msg::VehicleState& s);
nlohmann::json to_json(const msg::RsdState& s);
nlohmann::json to_json(const msg::TireForces& s);
nlohmann::json to_json(const msg::Health& s);

// Names of the DEGRADED_* bits set in `flags` ("tire_late", "tire_service_lost",
// "controller_lost", "fallback_model", "rejected_input").
nlohmann::json degraded_names(std::uint32_t flags);

}  // namespace deckhand::station
