#include <gtest/gtest.h>

#include "deckhand/record/topic_catalog.hpp"
#include "deckhand/record/topic_filter.hpp"

namespace deckhand::record {
namespace {

TEST(GlobMatch, StarAndQuestionMarkMatchRunsAndSingleCharacters) {
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("Vehicle*", "VehicleState"));
  EXPECT_TRUE(glob_match("*State", "RsdState"));
  EXPECT_TRUE(glob_match("R?dState", "RsdState"));
  EXPECT_TRUE(glob_match("*i*e*", "TireForces"));
  EXPECT_FALSE(glob_match("Vehicle", "VehicleState"));
  EXPECT_FALSE(glob_match("*Forces?", "TireForces"));
  EXPECT_FALSE(glob_match("R?State", "RsdState"));
}

TEST(TopicFilter, PatternsMatchTheFullNameOrTheNameWithoutTheDeckhandPrefix) {
  TopicFilter f;
  f.include = split_patterns("Vehicle*, deckhand/TireForces");
  EXPECT_TRUE(f.selects("deckhand/VehicleState"));
  EXPECT_TRUE(f.selects("deckhand/TireForces"));
  EXPECT_FALSE(f.selects("deckhand/RsdState"));
  TopicFilter all;
  all.exclude = {"Health"};
  EXPECT_TRUE(all.selects("deckhand/RsdState"));
  EXPECT_FALSE(all.selects("deckhand/Health"));
}

TEST(TopicCatalog, HoldsEveryTopicOfTheContractWithItsIdlTypeName) {
  ASSERT_EQ(contract_topics().size(), 8u);
  const ContractTopic* vs = find_contract_topic("deckhand/VehicleState");
  ASSERT_NE(vs, nullptr);
  EXPECT_EQ(vs->type_name, "deckhand::msg::VehicleState");
  EXPECT_EQ(find_contract_type("deckhand::msg::Health")->topic, "deckhand/Health");
  EXPECT_EQ(find_contract_topic("deckhand/Nope"), nullptr);
}

}  // namespace
}  // namespace deckhand::record
