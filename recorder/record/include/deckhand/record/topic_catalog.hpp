// The topics of the DDS contract (docs/dds_contract.md, idl/deckhand.idl) as the recorder and
// the replay see them: the topic name, the IDL type name (the MCAP schema name) and a factory
// of the raw-payload type support that matches the real writers and readers of that topic
// (dds::RawPayloadType::mirroring, keyed like the generated type).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TypeSupport.hpp>

namespace deckhand::record {

struct ContractTopic {
  std::string topic;       // "deckhand/VehicleState"
  std::string type_name;   // "deckhand::msg::VehicleState"
  std::function<eprosima::fastdds::dds::TypeSupport()> make_raw_type;  // a new raw type support
};

// Every topic of the contract, in the order of dds::TopicTraits.
const std::vector<ContractTopic>& contract_topics();

// The contract topic of a topic name or of an IDL type name; nullptr if none.
const ContractTopic* find_contract_topic(const std::string& topic);
const ContractTopic* find_contract_type(const std::string& type_name);

}  // namespace deckhand::record
