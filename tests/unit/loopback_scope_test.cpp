// confineToLoopback: an open deployment's participant reaches this host only
// (docs/security.md, "Open deployments").
#include <gtest/gtest.h>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/TCPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "teleop/transport/loopback_scope.hpp"
#include "teleop/transport/transport_error.hpp"

namespace {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastdds::dds::DomainParticipantQos;
using teleop::transport::confineToLoopback;

template <typename T>
std::shared_ptr<T> nth(const DomainParticipantQos& qos, std::size_t i) {
  return std::dynamic_pointer_cast<T>(qos.transport().user_transports.at(i));
}

TEST(LoopbackScope, TheBuiltinTransportsBecomeSharedMemoryAndLoopbackUdp) {
  DomainParticipantQos qos;
  ASSERT_TRUE(qos.transport().use_builtin_transports);
  confineToLoopback(qos, "p");
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  EXPECT_NE(nth<rtps::SharedMemTransportDescriptor>(qos, 0), nullptr);
  auto udp = nth<rtps::UDPv4TransportDescriptor>(qos, 1);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
}

TEST(LoopbackScope, TheProfilesUdpIsCopiedAndBoundToLoopbackItsSettingsKept) {
  DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  auto profile_udp4 = std::make_shared<rtps::UDPv4TransportDescriptor>();
  profile_udp4->interfaceWhiteList = {"192.0.2.7"};
  profile_udp4->sendBufferSize = 123456;
  auto profile_udp6 = std::make_shared<rtps::UDPv6TransportDescriptor>();
  qos.transport().user_transports = {profile_udp4, profile_udp6};
  confineToLoopback(qos, "p");
  auto udp4 = nth<rtps::UDPv4TransportDescriptor>(qos, 0);
  auto udp6 = nth<rtps::UDPv6TransportDescriptor>(qos, 1);
  ASSERT_NE(udp4, nullptr);
  ASSERT_NE(udp6, nullptr);
  EXPECT_EQ(udp4->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(udp4->sendBufferSize, 123456u);
  EXPECT_EQ(udp6->interfaceWhiteList, std::vector<std::string>{"::1"});
  // The profile registry shares its descriptors: they are never changed.
  EXPECT_NE(udp4, profile_udp4);
  EXPECT_EQ(profile_udp4->interfaceWhiteList, std::vector<std::string>{"192.0.2.7"});
  EXPECT_TRUE(profile_udp6->interfaceWhiteList.empty());
}

TEST(LoopbackScope, ATransportThatCannotBeConfinedIsRefusedNamingTheProfile) {
  DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports = {std::make_shared<rtps::TCPv4TransportDescriptor>()};
  try {
    confineToLoopback(qos, "lab_tcp");
    FAIL() << "a TCP transport was accepted";
  } catch (const teleop::transport::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("lab_tcp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("open_scope: network"), std::string::npos) << e.what();
  }
}

}  // namespace
