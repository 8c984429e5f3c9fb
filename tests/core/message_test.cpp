// The wire format of leader-to-follower messages, and when a controller sends
// one (docs/algorithm.md §5: open loop, NULL while avoiding, relays).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "controller_harness.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/core/formation.hpp"
#include "triflock/core/message.hpp"

namespace triflock::core {
namespace {

using testing::PositionMessage;
using testing::Readings;
using testing::Uav;

TEST(MessageWire, FitsACrazyflieRadioPacket) {
  EXPECT_LE(kMessageBytes, kMaxMessageBytes);
  EXPECT_LE(kMaxMessageBytes, 30u);
  Message m;
  std::uint8_t buffer[64];
  EXPECT_EQ(EncodeMessage(m, buffer), kMessageBytes);
}

TEST(MessageWire, RoundTripKeepsEveryField) {
  const float odd_values[] = {0.0f, -0.0f, 1.5f, -123.456f, 1e-30f, 3.0e38f, std::numeric_limits<float>::denorm_min()};
  std::uint32_t seq = 0;
  for (MessageKind kind : {MessageKind::kPosition, MessageKind::kDissolve, MessageKind::kAlive}) {
    for (float v : odd_values) {
      Message m;
      m.kind = kind;
      m.sender = 0xDEADBEEFu ^ seq;
      m.sequence = 0xFFFFFFFFu - seq++;
      m.flags = static_cast<std::uint8_t>(seq & 1 ? kFlagRoot : 0);
      m.waypoint = static_cast<std::uint16_t>(seq * 977);
      m.position[0] = v;
      m.position[1] = -v * 0.5f;
      m.position[2] = v + 2.0f;
      std::uint8_t wire[kMaxMessageBytes] = {};
      const std::size_t n = EncodeMessage(m, wire);
      ASSERT_LE(n, kMaxMessageBytes);
      Message back;
      ASSERT_TRUE(DecodeMessage(wire, n, &back));
      EXPECT_EQ(back.kind, m.kind);
      EXPECT_EQ(back.sender, m.sender);
      EXPECT_EQ(back.sequence, m.sequence);
      EXPECT_EQ(back.flags, m.flags);
      EXPECT_EQ(back.waypoint, m.waypoint);
      EXPECT_EQ(std::memcmp(back.position, m.position, sizeof m.position), 0) << "value " << v;
    }
  }
}

TEST(MessageWire, IsLittleEndian) {
  Message m;
  m.kind = MessageKind::kPosition;
  m.flags = kFlagRoot;
  m.sender = 0x04030201u;
  m.sequence = 0x0D0C0B0Au;
  m.waypoint = 0x0302;
  std::uint8_t wire[kMaxMessageBytes] = {};
  EncodeMessage(m, wire);
  EXPECT_EQ(wire[0], 1);     // kind
  EXPECT_EQ(wire[1], 0x01);  // flags
  EXPECT_EQ(wire[2], 0x01);  // sender, low byte first
  EXPECT_EQ(wire[5], 0x04);
  EXPECT_EQ(wire[6], 0x0A);  // sequence
  EXPECT_EQ(wire[9], 0x0D);
  EXPECT_EQ(wire[10], 0x02);  // waypoint
  EXPECT_EQ(wire[11], 0x03);
}

TEST(MessageWire, InvalidBytesAreRejectedAndLeaveTheMessageAlone) {
  Message m;
  m.sender = 7;
  std::uint8_t wire[kMaxMessageBytes] = {};
  const std::size_t n = EncodeMessage(m, wire);
  Message out;
  out.sender = 42;
  EXPECT_FALSE(DecodeMessage(wire, n - 1, &out)) << "short packet";
  EXPECT_FALSE(DecodeMessage(wire, n + 1, &out)) << "long packet";
  wire[0] = 0;
  EXPECT_FALSE(DecodeMessage(wire, n, &out)) << "unknown kind 0";
  wire[0] = 99;
  EXPECT_FALSE(DecodeMessage(wire, n, &out)) << "unknown kind 99";
  EXPECT_EQ(out.sender, 42u);
}

// --- when a controller sends ----------------------------------------------

TEST(Messaging, TeamLeaderSendsItsNewCoordinateInFreeSpace) {
  Uav leader = Uav::Leader({0, 0, 1}, {{3, 1, 1}});
  std::uint32_t last_sequence = 0;
  for (int i = 0; i < 20; ++i) {
    const ControllerOutput out = leader.Tick();
    ASSERT_TRUE(leader.LastMove(out).has_value());
    ASSERT_TRUE(out.send) << "decision " << i;
    EXPECT_EQ(out.message.kind, MessageKind::kPosition);
    EXPECT_EQ(out.message.sender, 0u);
    EXPECT_EQ(out.message.position[0], static_cast<float>(out.target.x));
    EXPECT_EQ(out.message.position[1], static_cast<float>(out.target.y));
    EXPECT_EQ(out.message.position[2], static_cast<float>(out.target.z));
    if (i > 0) {
      EXPECT_GT(out.message.sequence, last_sequence);
    }
    last_sequence = out.message.sequence;
  }
}

TEST(Messaging, NothingIsSentBetweenLatticeCoordinates) {
  Uav leader = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  leader.Tick();
  ControllerInput in;
  in.position = {0.05, 0, 1};
  ControllerOutput out;
  ControllerStep(leader.params(), &leader.mutable_state(), in, &out);
  EXPECT_FALSE(out.send);
}

TEST(Messaging, TeamLeaderSendsNullWhileAvoiding) {
  // each in-plane sensor, seen but not blocking, and blocking
  for (Dir d : {Dir::kFront, Dir::kBack, Dir::kLeft, Dir::kRight}) {
    for (double distance : {0.45, 0.3}) {
      Uav leader = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
      leader.Tick();  // first decision in free space (and the start announcement)
      const ControllerOutput out = leader.Tick(Readings({d}, distance));
      EXPECT_TRUE(leader.LastMove(out).has_value());
      EXPECT_NE(out.mode, Mode::kCruise);
      EXPECT_FALSE(out.send) << "sent a position while avoiding, sensor " << testing::DirName(d) << " at "
                             << distance;
    }
  }
  // a ceiling alone is no obstacle in the XY plane: the position is sent
  Uav leader = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  leader.Tick();
  const ControllerOutput out = leader.Tick(Readings({Dir::kTop}, 0.3));
  EXPECT_TRUE(out.send);
}

TEST(Messaging, SendingResumesAfterTheObstacle) {
  Uav leader = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  leader.Tick();
  const ControllerOutput avoiding = leader.Tick(Readings({Dir::kFront}, 0.3));
  EXPECT_FALSE(avoiding.send);
  bool sent = false;
  for (int i = 0; i < 40 && !sent; ++i) sent = leader.Tick().send;
  EXPECT_TRUE(sent) << "a leader past the obstacle must send again";
}

TEST(Messaging, LeaderAnnouncesItsStartOnTheFirstTick) {
  // even when it does not move (it waits for followers to assemble)
  ControllerParams p;
  p.depart_time_s = 5.0;
  Uav leader = Uav::Leader({1, 2, 1}, {{3, 0, 1}}, p);
  const ControllerOutput out = leader.Tick({}, {}, 0.0);
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.message.kind, MessageKind::kPosition);
  EXPECT_EQ(out.message.position[0], 1.0f);
  EXPECT_EQ(out.message.position[1], 2.0f);
  EXPECT_FALSE(leader.LastMove(out).has_value());
  EXPECT_EQ(out.mode, Mode::kWait);
}

TEST(Messaging, FollowerThatLeadsRelaysItsOwnPosition) {
  const Vec3 offset = ToCore(SlotOffset(Side::kLeft, 1.0, kPiD / 6));
  ControllerParams p;
  p.relays = true;
  Uav relay = Uav::Follower(1, 0, offset, offset, p);
  // the team leader moved 1 m ahead: the relay's slot moved with it
  const ControllerOutput out = relay.Tick({}, {PositionMessage(0, 1, {1, 0, 0})});
  const auto dir = relay.LastMove(out);
  ASSERT_TRUE(dir.has_value());
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.message.kind, MessageKind::kPosition);
  EXPECT_EQ(out.message.sender, 1u);
  EXPECT_EQ(out.message.position[0], static_cast<float>(out.target.x));
  EXPECT_EQ(out.message.position[1], static_cast<float>(out.target.y));
  EXPECT_EQ(out.message.position[2], static_cast<float>(out.target.z));
  // and on later free-space moves too
  for (int i = 0; i < 5; ++i) {
    const ControllerOutput next = relay.Tick();
    if (relay.LastMove(next)) {
      EXPECT_TRUE(next.send);
      EXPECT_EQ(next.message.sender, 1u);
      EXPECT_EQ(next.message.position[0], static_cast<float>(next.target.x));
    }
  }
  // but not while avoiding
  const ControllerOutput avoiding = relay.Tick(Readings({Dir::kFront}, 0.3));
  EXPECT_FALSE(avoiding.send);
}

TEST(Messaging, FollowerWithoutFollowersSendsNothing) {
  const Vec3 offset = ToCore(SlotOffset(Side::kRight, 1.0, kPiD / 6));
  Uav follower = Uav::Follower(2, 0, offset, offset);
  const ControllerOutput first = follower.Tick({}, {PositionMessage(0, 1, {1, 0, 0})});
  ASSERT_TRUE(follower.LastMove(first).has_value());
  EXPECT_FALSE(first.send);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(follower.Tick().send);
}

TEST(Messaging, FollowerIgnoresOtherSendersAndStaleSequences) {
  const Vec3 offset = ToCore(SlotOffset(Side::kRight, 1.0, kPiD / 6));
  Uav follower = Uav::Follower(2, 0, offset, offset);
  // a message from a UAV that is not its leader gives it no slot
  const ControllerOutput other = follower.Tick({}, {PositionMessage(5, 1, {1, 0, 0})});
  EXPECT_FALSE(follower.LastMove(other).has_value());
  EXPECT_EQ(other.mode, Mode::kWait);
  EXPECT_FALSE(follower.state().has_leader_position);
  // its leader's message does
  follower.Tick({}, {PositionMessage(0, 10, {0, 0, 0})});
  ASSERT_TRUE(follower.state().has_leader_position);
  // an older sequence number is ignored
  const ControllerOutput stale = follower.Tick({}, {PositionMessage(0, 3, {2, 0, 0})});
  EXPECT_FALSE(follower.LastMove(stale).has_value());
  EXPECT_EQ(follower.state().leader_position.x, 0.0);
}

}  // namespace
}  // namespace triflock::core
