// The station's RsdCommand rate against its command writer's offered deadline
// (station/bridge command_rate.hpp).
#include "deckhand/station/command_rate.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace deckhand::station {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string refusal(double requested_hz, double deadline_s, const std::string& profile) {
  try {
    command_rate_hz(requested_hz, deadline_s, profile);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(CommandRate, DerivedRateSendsTwoSamplesPerDeadline) {
  // deckhand_command_writer offers 20 ms: 100 Hz, a period of half the deadline.
  EXPECT_DOUBLE_EQ(command_rate_hz(0.0, 0.020, "deckhand_command_writer"), 100.0);
  for (double deadline_s : {0.001, 0.05, 1.0}) {
    const double hz = command_rate_hz(0.0, deadline_s, "p");
    EXPECT_DOUBLE_EQ(1.0 / hz, 0.5 * deadline_s) << deadline_s;
  }
}

TEST(CommandRate, AConfiguredRateFasterThanTheDeadlineIsKept) {
  EXPECT_DOUBLE_EQ(command_rate_hz(200.0, 0.020, "p"), 200.0);
  EXPECT_DOUBLE_EQ(command_rate_hz(50.001, 0.020, "p"), 50.001);  // period just under 20 ms
}

TEST(CommandRate, AConfiguredRateThatCannotMeetTheDeadlineIsRefusedNamingTheProfile) {
  // 50 Hz has a period of exactly the deadline: one late sample misses it. Refused, as is slower.
  for (double hz : {50.0, 30.0, 0.5}) {
    const std::string why = refusal(hz, 0.020, "deckhand_command_writer");
    ASSERT_FALSE(why.empty()) << hz << " Hz was accepted";
    EXPECT_NE(why.find("deckhand_command_writer"), std::string::npos) << why;
    EXPECT_NE(why.find("0.02 s"), std::string::npos) << why;      // the deadline
    EXPECT_NE(why.find("more than 50 Hz"), std::string::npos) << why;  // what it needs
  }
}

TEST(CommandRate, WithoutADeadlineTheConfiguredRateOrTheDefaultIsUsed) {
  EXPECT_DOUBLE_EQ(command_rate_hz(0.0, kInf, "p"), kNoDeadlineCommandHz);
  EXPECT_DOUBLE_EQ(command_rate_hz(5.0, kInf, "p"), 5.0);
}

TEST(CommandRate, ARateOrDeadlineThatIsNotOneIsRefused) {
  for (double hz : {-1.0, kNaN, kInf}) {
    const std::string why = refusal(hz, 0.020, "my_profile");
    EXPECT_NE(why.find("my_profile"), std::string::npos) << hz << ": " << why;
  }
  for (double deadline_s : {0.0, -0.02, kNaN}) {
    const std::string why = refusal(0.0, deadline_s, "my_profile");
    EXPECT_NE(why.find("my_profile"), std::string::npos) << deadline_s << ": " << why;
  }
}

}  // namespace
}  // namespace deckhand::station
