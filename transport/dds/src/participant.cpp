#include "deckhand/dds/participant.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <typeinfo>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "deckhand/dds/dds_error.hpp"
#include "deckhand/dds/security.hpp"
#include "participant_core.hpp"

namespace deckhand::dds {

namespace detail {
void keep_sanitizer_defaults() noexcept;  // sanitizer_fastdds.cpp
}  // namespace detail

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

const char* env_or_null(const char* name) {
  const char* v = std::getenv(name);
  return (v != nullptr && *v != '\0') ? v : nullptr;
}

// $DECKHAND_DISCOVERY_SERVER replaces the profile's server list (client profiles only).
void apply_discovery_server_env(fdds::DomainParticipantQos& qos, const std::string& where) {
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  const bool is_client = discovery.discoveryProtocol == DiscoveryProtocol_t::CLIENT ||
                         discovery.discoveryProtocol == DiscoveryProtocol_t::SUPER_CLIENT;
  const char* env = env_or_null(kDiscoveryServerEnv);
  if (env == nullptr || !is_client) return;
  eprosima::fastdds::rtps::RemoteServerList_t servers;
  if (!eprosima::fastdds::rtps::load_environment_server_info(env, servers) || servers.empty()) {
    throw DdsError(std::string("deckhand::dds: cannot parse $") + kDiscoveryServerEnv + "='" +
                   env + "' (expected ip:port[;ip:port...]) for " + where);
  }
  discovery.m_DiscoveryServers = servers;
}

// $DECKHAND_DDS_INTERFACES restricts every UDPv4 transport of the profile. The descriptors
// come shared from the XML registry: replace them with modified copies.
// 127.0.0.1 is always allowed as well: Fast DDS 2.9 sends to a peer's address that belongs to
// this host (e.g. a Discovery Server on the same host, bound to the host's network address)
// through loopback, and drops that locator when loopback is not in the whitelist -- a client
// then never reaches its own host's server. Loopback locators are not announced to peers.
void apply_interfaces_env(fdds::DomainParticipantQos& qos) {
  const char* env = env_or_null(kInterfacesEnv);
  if (env == nullptr) return;
  std::vector<std::string> addresses;
  std::stringstream list(env);
  for (std::string a; std::getline(list, a, ',');) {
    if (!a.empty()) addresses.push_back(a);
  }
  if (std::find(addresses.begin(), addresses.end(), "127.0.0.1") == addresses.end()) {
    addresses.emplace_back("127.0.0.1");
  }
  using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  for (auto& descriptor : qos.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<UDPv4TransportDescriptor>(descriptor)) {
      auto copy = std::make_shared<UDPv4TransportDescriptor>(*udp);
      copy->interfaceWhiteList = addresses;
      descriptor = copy;
    }
  }
}

}  // namespace

namespace detail {

ParticipantCore::~ParticipantCore() {
  if (participant == nullptr) return;
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

}  // namespace detail

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<detail::ParticipantCore>()) {
  detail::keep_sanitizer_defaults();  // links the ASan defaults into every DDS binary
  auto& core = *core_;
  std::string source;
  core.profiles_file = resolve_profiles_file(options.profiles_file, &source);
  core.profile = options.profile;
  core.domain_id = resolve_domain_id(options.domain_id);
  load_profiles_file(core.profiles_file, source);

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  const std::string where = "participant profile '" + core.profile + "' of '" + core.profiles_file + "'";
  if (factory->get_participant_qos_from_profile(core.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("deckhand::dds: no " + where);
  }
  qos.name(options.name);
  apply_discovery_server_env(qos, where);
  apply_interfaces_env(qos);
  core.identity = apply_security(qos, SecuritySelection{options.security_dir, options.identity, options.name}, where);

  core.participant = factory->create_participant(core.domain_id, qos);
  if (core.participant == nullptr) {
    throw DdsError("deckhand::dds: cannot create a DDS participant on domain " +
                   std::to_string(core.domain_id) + " with " + where +
                   (core.identity.empty() ? std::string()
                                          : " as DDS Security identity '" + core.identity +
                                                "' (its certificate, key, permissions and the governance"
                                                " must be valid and signed by the CA, and the permissions"
                                                " must name its certificate subject)") +
                   " (see the Fast DDS log above)");
  }
  core.publisher = core.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  core.subscriber = core.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (core.publisher == nullptr || core.subscriber == nullptr) {
    throw DdsError("deckhand::dds: cannot create the publisher/subscriber of " + where);
  }
}

Participant::~Participant() = default;

std::uint32_t Participant::domain_id() const { return core_->domain_id; }
const std::string& Participant::profile() const { return core_->profile; }
const std::string& Participant::profiles_file() const { return core_->profiles_file; }
const std::string& Participant::security_identity() const { return core_->identity; }
fdds::DomainParticipant* Participant::native() const { return core_->participant; }
fdds::Publisher* Participant::publisher() const { return core_->publisher; }
fdds::Subscriber* Participant::subscriber() const { return core_->subscriber; }

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  auto& core = *core_;
  std::lock_guard<std::mutex> lock(core.mutex);
  const std::string type_name = type.get_type_name();
  const auto registered = core.type_classes.find(type_name);
  const char* type_class = typeid(*type.get()).name();
  if (registered == core.type_classes.end()) {
    if (type.register_type(core.participant) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("deckhand::dds: cannot register type '" + type_name + "'");
    }
    core.type_classes.emplace(type_name, type_class);
  } else if (registered->second != type_class) {
    throw DdsError("deckhand::dds: type '" + type_name +
                   "' is already registered in this participant with another type support "
                   "(raw and generated endpoints of one type need separate participants)");
  }
  const auto existing = core.topics.find(name);
  if (existing != core.topics.end()) {
    if (existing->second->get_type_name() != type_name) {
      throw DdsError("deckhand::dds: topic '" + name + "' exists with type '" +
                     existing->second->get_type_name() + "', not '" + type_name + "'");
    }
    return existing->second;
  }
  fdds::Topic* topic = core.participant->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("deckhand::dds: cannot create topic '" + name + "' of type '" + type_name + "'");
  }
  core.topics.emplace(name, topic);
  return topic;
}

}  // namespace deckhand::dds
