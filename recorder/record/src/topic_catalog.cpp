#include "deckhand/record/topic_catalog.hpp"

#include "deckhand/dds/raw_payload.hpp"
#include "deckhand/dds/topic_traits.hpp"

namespace deckhand::record {
namespace {

template <class T>
ContractTopic entry() {
  using PubSub = typename dds::TopicTraits<T>::PubSubType;
  return ContractTopic{dds::TopicTraits<T>::topic, PubSub().getName(),
                       [] { return dds::RawPayloadType::mirroring<PubSub>(); }};
}

}  // namespace

const std::vector<ContractTopic>& contract_topics() {
  static const std::vector<ContractTopic> topics = {
      entry<msg::VehicleState>(), entry<msg::TireForces>(), entry<msg::RsdState>(), entry<msg::RsdCommand>(),
      entry<msg::SimControl>(),   entry<msg::ShipMotion>(), entry<msg::SimClock>(), entry<msg::Health>()};
  return topics;
}

const ContractTopic* find_contract_topic(const std::string& topic) {
  for (const auto& t : contract_topics()) {
    if (t.topic == topic) return &t;
  }
  return nullptr;
}

const ContractTopic* find_contract_type(const std::string& type_name) {
  for (const auto& t : contract_topics()) {
    if (t.type_name == type_name) return &t;
  }
  return nullptr;
}

}  // namespace deckhand::record
