// Who may command the station. Bound to a loopback address (the default, 127.0.0.1) every
// browser on this host may command; bound to anything else the station makes a random token
// (printed at start in the URL) and refuses commands from sessions that did not present it
// (they may still watch). Pure functions.
#pragma once

#include <string>
#include <string_view>

namespace deckhand::station {

// 127.0.0.0/8, ::1 and "localhost".
bool is_loopback_address(std::string_view address);
// 32 hex digits from std::random_device.
std::string make_token();
// Compares in time independent of where they differ.
bool tokens_equal(std::string_view a, std::string_view b);
// The value of `key` in a URL query ("/ws?token=ab&x=1"), empty when absent.
std::string query_value(std::string_view target, std::string_view key);

}  // namespace deckhand::station
