// The text of idl/deckhand.idl, compiled in: the schema (encoding `omgidl`) of every
// recorded channel, so a recording describes its own messages (Foxglove's OMG IDL decoder
// reads it with the schema name, e.g. "deckhand::msg::VehicleState", as the root type).
#pragma once

#include <string>

namespace deckhand::record {

const std::string& idl_text();

}  // namespace deckhand::record
