// Readers and writers inside one process. Every TEST opens DDS on a domain of its own (10..29,
// see tests/README.md), so that tests run in parallel by ctest never see each other's samples.
// Every wait for data is bounded by a deadline.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "superion/transport/image_conversions.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/topics.h"
#include "superion/transport/type_names.h"
#include "superion/transport/writer.h"

namespace superion::transport {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kTimeout = 5s;

// Takes from reader until n samples arrived or the timeout passed.
template <class T>
std::vector<Sample<T>> take_n(Reader<T>& reader, std::size_t n,
                              std::chrono::milliseconds timeout = kTimeout) {
  std::vector<Sample<T>> out;
  const auto deadline = Clock::now() + timeout;
  while (out.size() < n && Clock::now() < deadline) {
    reader.wait(std::min<Clock::duration>(deadline - Clock::now(), 100ms));
    reader.take(out, 256);
  }
  return out;
}

msg::OperatorCommand command(std::uint64_t id) {
  msg::OperatorCommand c;
  c.header = {{1700000000 + static_cast<std::int32_t>(id), static_cast<std::uint32_t>(id * 1000)},
              "console"};
  c.command_id = id;
  c.issuer = "operator-console@topside";
  c.target_role = id % 2 == 0 ? "auv" : "hrov";
  c.kind = static_cast<msg::CommandKind>(id % 8);
  c.roi = {1.0F + static_cast<float>(id), 2.5F, 64.0F, 32.0F};
  c.roi_frame_stamp = {1699999999, static_cast<std::uint32_t>(id)};
  c.model_id = "model_" + std::to_string(id);
  c.pose_seq = static_cast<std::uint32_t>(id * 3);
  return c;
}

msg::Heartbeat heartbeat() {
  msg::Heartbeat hb;
  hb.header = {{1700000100, 5}, ""};
  hb.process = "superion-engine";
  hb.role = "auv";
  hb.seq = 12345678901ULL;
  hb.uptime_s = 3600.25;
  hb.pipelines = {{"tracker", 29.5F}, {"ibvs", 30.0F}, {"preview", 5.0F}};
  hb.last_error = "camera: frame dropped";
  return hb;
}

msg::TrackState track_state(std::uint32_t i) {
  msg::TrackState s;
  s.header = {{1700000200, i}, "camera"};
  s.mode = msg::TrackMode::track;
  s.corners = {{{1, 2}, {30, 2}, {30, 40}, {1, 40}}};
  s.box = {1, 2, 29, 38};
  s.image_width = 640;
  s.image_height = 480;
  s.inliers = i;
  s.matches = 2 * i;
  s.phog_distance = 0.25F;  // finite: NaN would make == false
  s.tracker_confidence = 0.9F;
  s.processing_time_ms = 4.5F;
  return s;
}

msg::Image mono8_image(std::uint32_t width, std::uint32_t height, std::uint8_t fill) {
  msg::Image image;
  image.header = {{1700000300, 0}, "camera"};
  image.width = width;
  image.height = height;
  image.encoding = "mono8";
  image.step = width;
  image.data.assign(std::size_t{width} * height, fill);
  return image;
}

// A 4x3 mono8 image whose data is 2 bytes short of step x height (12): the reader must refuse it.
msg::Image short_data_image() {
  msg::Image image = mono8_image(4, 3, 1);
  image.data.resize(10);
  return image;
}

// A reliable image writer and reader in one participant of `domain`, matched.
struct ImageLink {
  explicit ImageLink(int domain)
      : participant(domain, "pubsub_test"),
        writer(participant, topics::kAuvImage, Qos::reliable_stream()),
        reader(participant, topics::kAuvImage, Qos::reliable_stream()) {
    EXPECT_TRUE(writer.wait_for_readers(1, 5000ms));
  }
  Participant participant;
  Writer<msg::Image> writer;
  Reader<msg::Image> reader;
};

// --- type names -----------------------------------------------------------------------------------
TEST(TypeNames, AreTheRos2Names) {
  EXPECT_EQ(type_name<msg::Image>(), "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(type_name<msg::CompressedImage>(), "sensor_msgs::msg::dds_::CompressedImage_");
  EXPECT_EQ(type_name<msg::PointCloud2>(), "sensor_msgs::msg::dds_::PointCloud2_");
  EXPECT_EQ(type_name<msg::TwistStamped>(), "geometry_msgs::msg::dds_::TwistStamped_");
  EXPECT_EQ(type_name<msg::OperatorCommand>(), "superion_msgs::msg::dds_::OperatorCommand_");
  EXPECT_EQ(type_name<msg::Heartbeat>(), "superion_msgs::msg::dds_::Heartbeat_");
}

// --- round trips ----------------------------------------------------------------------------------
TEST(PubSub, HundredCommandsArriveEqualAndInOrder) {
  Participant participant(10, "pubsub_test");
  Writer<msg::OperatorCommand> writer(participant, topics::kOperatorCommand, Qos::command());
  Reader<msg::OperatorCommand> reader(participant, topics::kOperatorCommand, Qos::command());
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));

  for (std::uint64_t id = 1; id <= 100; ++id) {
    const Status s = writer.write(command(id));
    ASSERT_TRUE(s) << s.message();
  }
  const auto received = take_n(reader, 100);
  ASSERT_EQ(received.size(), 100U);
  for (std::uint64_t id = 1; id <= 100; ++id) {
    EXPECT_EQ(received[id - 1].data, command(id)) << "command " << id;
  }
  EXPECT_EQ(reader.rejected_count(), 0U);
  EXPECT_GT(received.front().info.source_timestamp_ns, 0);
}

TEST(PubSub, HeartbeatWithPipelinesRoundTripsBetweenTwoParticipants) {
  Participant sender(11, "pubsub_sender");
  Participant receiver(11, "pubsub_receiver");
  Writer<msg::Heartbeat> writer(sender, topics::kHeartbeat, Qos::state());
  Reader<msg::Heartbeat> reader(receiver, topics::kHeartbeat, Qos::state());
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));

  ASSERT_TRUE(writer.write(heartbeat()));
  const auto received = take_n(reader, 1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].data, heartbeat());
  EXPECT_EQ(received[0].data.pipelines.size(), 3U);
}

// A domain is deleted with its last participant (so that Cyclone's clean-up finishes before main
// returns, docs/design.md), not with any earlier one, and a later participant makes it again.
// Domain 106.
TEST(PubSub, ADomainOutlivesEveryParticipantButItsLastAndComesBackAfterIt) {
  const auto round_trip = [](Participant& participant, std::uint64_t id) {
    Writer<msg::OperatorCommand> writer(participant, topics::kOperatorCommand, Qos::command());
    Reader<msg::OperatorCommand> reader(participant, topics::kOperatorCommand, Qos::command());
    if (!writer.wait_for_readers(1, 5000ms) || !writer.write(command(id))) return false;
    const auto received = take_n(reader, 1);
    return received.size() == 1 && received[0].data == command(id);
  };
  {
    auto first = std::make_unique<Participant>(106, "pubsub_first");
    Participant second(106, "pubsub_second");
    first.reset();
    EXPECT_TRUE(round_trip(second, 1)) << "the domain went with a participant that was not its last";
  }
  Participant again(106, "pubsub_again");
  EXPECT_TRUE(round_trip(again, 2)) << "the domain did not come back after its last participant";
}

// --- bounds checked when written ------------------------------------------------------------------
TEST(PubSub, TooLongIssuerIsNotWritten) {
  Participant participant(12, "pubsub_test");
  Writer<msg::OperatorCommand> writer(participant, topics::kOperatorCommand, Qos::command());
  Reader<msg::OperatorCommand> reader(participant, topics::kOperatorCommand, Qos::command());
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));

  msg::OperatorCommand too_long = command(1);
  too_long.issuer = std::string(msg::kMaxIdLength + 1, 'i');
  const Status s = writer.write(too_long);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("issuer"));
  EXPECT_THAT(s.message(), HasSubstr("65 characters"));

  msg::OperatorCommand at_limit = command(2);
  at_limit.issuer = std::string(msg::kMaxIdLength, 'j');
  ASSERT_TRUE(writer.write(at_limit));
  // Reliable and in order: if the rejected one had been sent it would arrive first.
  const auto received = take_n(reader, 1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].data, at_limit);
  EXPECT_FALSE(reader.wait(50ms));
}

TEST(PubSub, HeartbeatWithNinePipelinesIsNotWritten) {
  Participant participant(13, "pubsub_test");
  Writer<msg::Heartbeat> writer(participant, topics::kHeartbeat, Qos::state(8));
  Reader<msg::Heartbeat> reader(participant, topics::kHeartbeat, Qos::state(8));
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));

  msg::Heartbeat nine = heartbeat();
  nine.pipelines.assign(msg::kMaxPipelines + 1, {"p", 1.0F});
  const Status s = writer.write(nine);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("pipelines"));
  EXPECT_THAT(s.message(), HasSubstr("9 entries"));

  msg::Heartbeat long_name = heartbeat();
  long_name.pipelines[1].name = std::string(msg::kMaxNameLength + 1, 'n');
  EXPECT_THAT(writer.write(long_name).message(), HasSubstr("pipelines.name"));

  msg::Heartbeat eight = heartbeat();
  eight.pipelines.assign(msg::kMaxPipelines, {"p", 2.0F});
  ASSERT_TRUE(writer.write(eight));
  const auto received = take_n(reader, 1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].data, eight);
  EXPECT_FALSE(reader.wait(50ms));
}

// --- QoS ------------------------------------------------------------------------------------------
TEST(PubSub, TransientLocalGivesALateReaderTheLastState) {
  Participant participant(14, "pubsub_test");
  Writer<msg::TrackState> writer(participant, topics::kAuvTrackState, Qos::state());
  for (std::uint32_t i = 1; i <= 3; ++i) ASSERT_TRUE(writer.write(track_state(i)));

  Reader<msg::TrackState> reader(participant, topics::kAuvTrackState, Qos::state());
  ASSERT_TRUE(reader.wait_for_writers(1, 5000ms));
  const auto received = take_n(reader, 1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].data, track_state(3));
  // Depth 1: nothing older follows.
  std::vector<Sample<msg::TrackState>> more;
  reader.wait(50ms);
  EXPECT_EQ(reader.take(more), 0U);
}

TEST(PubSub, WaitOnAnEmptyTopicBlocksForTheTimeout) {
  Participant participant(15, "pubsub_test");
  Reader<msg::TwistStamped> reader(participant, topics::kAuvVelocityCommand, Qos::sensor());
  const auto start = Clock::now();
  EXPECT_FALSE(reader.wait(50ms));
  EXPECT_GE(Clock::now() - start, 30ms);
}

// --- validation on the reader side ----------------------------------------------------------------
TEST(PubSub, MalformedImageIsRejectedAndTheNextOneReceived) {
  ImageLink link(16);
  auto& writer = link.writer;
  auto& reader = link.reader;
  ASSERT_TRUE(writer.write(short_data_image()));  // the writer does not validate: the reader must
  const msg::Image valid = mono8_image(4, 3, 2);
  ASSERT_TRUE(writer.write(valid));

  const auto received = take_n(reader, 1);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].data, valid);
  EXPECT_EQ(reader.rejected_count(), 1U);
  EXPECT_THAT(reader.last_rejection(), HasSubstr("needs"));
}

TEST(PubSub, MalformedImageAloneGivesNothing) {
  ImageLink link(17);
  auto& writer = link.writer;
  auto& reader = link.reader;

  msg::Image malformed = mono8_image(4, 3, 1);
  malformed.encoding = "yuv422";
  ASSERT_TRUE(writer.write(malformed));
  ASSERT_TRUE(reader.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(kTimeout)));
  std::vector<Sample<msg::Image>> out;
  EXPECT_EQ(reader.take(out), 0U);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(reader.rejected_count(), 1U);
  EXPECT_THAT(reader.last_rejection(), HasSubstr("unknown encoding"));
}

// --- take_newest: only the newest sample is converted, into storage that stays -------------------
TEST(PubSub, TakeNewestKeepsOnlyTheNewestAndReusesItsStorage) {
  ImageLink link(21);
  auto& writer = link.writer;
  auto& reader = link.reader;

  Sample<msg::Image> newest;
  std::size_t dropped = 99;
  EXPECT_FALSE(reader.take_newest(newest, &dropped));  // nothing yet
  EXPECT_EQ(dropped, 0U);

  for (std::uint8_t fill = 1; fill <= 3; ++fill) ASSERT_TRUE(writer.write(mono8_image(64, 48, fill)));
  // Wait until all three are in the reader's cache (reliable, history of the default depth).
  const auto deadline = Clock::now() + kTimeout;
  bool got = false;
  std::size_t dropped_total = 0;
  std::uint8_t last_fill = 0;
  while (last_fill != 3 && Clock::now() < deadline) {
    if (!reader.wait(100ms)) continue;
    if (reader.take_newest(newest, &dropped)) {
      got = true;
      dropped_total += dropped;
      last_fill = newest.data.data.front();
    }
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(newest.data, mono8_image(64, 48, 3));
  EXPECT_GT(newest.info.source_timestamp_ns, 0);
  EXPECT_LE(dropped_total, 2U);

  // The next frame of the same size lands in the same buffer: nothing is allocated.
  const std::uint8_t* storage = newest.data.data.data();
  ASSERT_TRUE(writer.write(mono8_image(64, 48, 4)));
  got = false;
  while (!got && Clock::now() < deadline + kTimeout) {
    if (reader.wait(100ms)) got = reader.take_newest(newest, &dropped);
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(newest.data.data.front(), 4);
  EXPECT_EQ(newest.data.data.data(), storage);
}

TEST(PubSub, TakeNewestRejectsAMalformedNewestSample) {
  ImageLink link(22);
  auto& writer = link.writer;
  auto& reader = link.reader;
  ASSERT_TRUE(writer.write(short_data_image()));
  ASSERT_TRUE(reader.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(kTimeout)));
  Sample<msg::Image> newest;
  EXPECT_FALSE(reader.take_newest(newest));
  EXPECT_EQ(reader.rejected_count(), 1U);
  EXPECT_THAT(reader.last_rejection(), HasSubstr("needs"));
}

// --- WaitSet --------------------------------------------------------------------------------------
TEST(PubSub, WaitSetWakesOnEitherReaderAndOnWake) {
  Participant participant(18, "pubsub_test");
  Writer<msg::TwistStamped> twist_writer(participant, topics::kAuvVelocityCommand,
                                         Qos::reliable_stream());
  Writer<msg::Heartbeat> heartbeat_writer(participant, topics::kHeartbeat, Qos::state());
  Reader<msg::TwistStamped> twist_reader(participant, topics::kAuvVelocityCommand,
                                         Qos::reliable_stream());
  Reader<msg::Heartbeat> heartbeat_reader(participant, topics::kHeartbeat, Qos::state());
  ASSERT_TRUE(twist_writer.wait_for_readers(1, 5000ms));
  ASSERT_TRUE(heartbeat_writer.wait_for_readers(1, 5000ms));

  WaitSet waitset(participant);
  waitset.attach(twist_reader);
  waitset.attach(heartbeat_reader);
  EXPECT_FALSE(waitset.wait(20ms));

  // Data on the first reader.
  msg::TwistStamped twist;
  twist.twist.linear.x = 0.3;
  ASSERT_TRUE(twist_writer.write(twist));
  EXPECT_TRUE(waitset.wait(kTimeout));
  std::vector<Sample<msg::TwistStamped>> twists;
  EXPECT_EQ(twist_reader.take(twists), 1U);
  EXPECT_FALSE(waitset.wait(20ms));  // taken: nothing left to wake on

  // Data on the second reader.
  ASSERT_TRUE(heartbeat_writer.write(heartbeat()));
  EXPECT_TRUE(waitset.wait(kTimeout));
  std::vector<Sample<msg::Heartbeat>> heartbeats;
  EXPECT_EQ(heartbeat_reader.take(heartbeats), 1U);
  EXPECT_FALSE(waitset.wait(20ms));

  // wake() from another thread interrupts a long wait, and wakes it once.
  const auto start = Clock::now();
  std::thread waker([&waitset] {
    std::this_thread::sleep_for(50ms);
    waitset.wake();
  });
  const bool woken = waitset.wait(kTimeout);
  const auto waited = Clock::now() - start;
  waker.join();
  EXPECT_TRUE(woken);
  EXPECT_LT(waited, 4s);
  EXPECT_FALSE(waitset.wait(20ms));

  // wake() before wait() is not lost.
  waitset.wake();
  EXPECT_TRUE(waitset.wait(kTimeout));
  EXPECT_FALSE(waitset.wait(20ms));
}

// --- raw samples ----------------------------------------------------------------------------------
TEST(PubSub, TakeRawReturnsTheSerializedImage) {
  Participant participant(19, "pubsub_test");
  Writer<msg::Image> writer(participant, topics::kAuvImage, Qos::reliable_stream());
  Reader<msg::Image> reader(participant, topics::kAuvImage, Qos::reliable_stream());
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));

  const msg::Image image = mono8_image(32, 16, 9);
  const std::int64_t stamp_ns = 1700000000123456789LL;
  ASSERT_TRUE(writer.write(image, stamp_ns));

  std::vector<RawSample> raw;
  const auto deadline = Clock::now() + kTimeout;
  while (raw.empty() && Clock::now() < deadline) {
    reader.wait(100ms);
    reader.take_raw(raw);
  }
  ASSERT_EQ(raw.size(), 1U);
  EXPECT_GT(raw[0].cdr.size(), image.data.size());
  ASSERT_GE(raw[0].cdr.size(), 4U);
  EXPECT_EQ(raw[0].cdr[0], 0x00);  // encapsulation: CDR or XCDR2, either byte order
  EXPECT_LE(raw[0].cdr[1], 0x0B);
  EXPECT_EQ(raw[0].info.source_timestamp_ns, stamp_ns);
  EXPECT_GT(raw[0].info.publication_handle, 0U);

  // Taken raw: the typed reader has nothing left.
  std::vector<Sample<msg::Image>> typed;
  EXPECT_EQ(reader.take(typed), 0U);
}

}  // namespace
}  // namespace superion::transport
