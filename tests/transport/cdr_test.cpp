// CDR without DDS: to_cdr gives the bytes a Cyclone writer sends, from_cdr reads them back, and
// corrupt input is an error. Domain 20 (one in-process writer/reader pair for the comparison).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <chrono>

#include "superion/transport/cdr.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/writer.h"

namespace superion::transport {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

msg::Image small_image() {
  msg::Image m;
  m.header = {{12, 345}, "cam"};
  m.height = 2;
  m.width = 3;
  m.encoding = "rgb8";
  m.step = 9;
  m.data.resize(18);
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<std::uint8_t>(i * 7);
  return m;
}

msg::Heartbeat heartbeat() {
  msg::Heartbeat h;
  h.header = {{1, 2}, "x"};
  h.process = "engine";
  h.role = "auv";
  h.seq = 99;
  h.uptime_s = 12.5;
  h.pipelines = {{"auv", 29.5F}, {"watchdog", 50.0F}};
  h.last_error = "none";
  return h;
}

TEST(Cdr, RoundTripOfAnImageAndAHeartbeat) {
  auto image_bytes = to_cdr(small_image());
  ASSERT_TRUE(image_bytes) << image_bytes.error();
  auto image = from_cdr<msg::Image>(image_bytes.value());
  ASSERT_TRUE(image) << image.error();
  EXPECT_EQ(image.value(), small_image());

  auto hb_bytes = to_cdr(heartbeat());
  ASSERT_TRUE(hb_bytes);
  auto hb = from_cdr<msg::Heartbeat>(hb_bytes.value());
  ASSERT_TRUE(hb) << hb.error();
  EXPECT_EQ(hb.value(), heartbeat());
}

TEST(Cdr, ToCdrMatchesWhatAWriterSends) {
  Participant participant(20, "cdr_test");
  Writer<msg::Image> writer(participant, "rt/test/cdr", Qos::reliable_stream());
  Reader<msg::Image> reader(participant, "rt/test/cdr", Qos::reliable_stream());
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(writer.write(small_image()));
  std::vector<RawSample> raw;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (raw.empty() && std::chrono::steady_clock::now() < deadline) {
    if (reader.wait(100ms)) reader.take_raw(raw);
  }
  ASSERT_EQ(raw.size(), 1U);
  auto ours = to_cdr(small_image());
  ASSERT_TRUE(ours);
  EXPECT_EQ(ours.value(), raw[0].cdr);
}

TEST(Cdr, EveryTruncationIsAnErrorNotACrash) {
  auto bytes = to_cdr(small_image());
  ASSERT_TRUE(bytes);
  const auto& full = bytes.value();
  for (std::size_t n = 0; n + 4 < full.size(); ++n) {  // shorter than payload + padding
    std::vector<std::uint8_t> cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
    if (n >= 4) cut[3] = 0;  // no padding claimed
    auto decoded = from_cdr<msg::Image>(cut);
    EXPECT_FALSE(decoded) << "accepted " << n << " of " << full.size() << " bytes";
  }
}

TEST(Cdr, ALengthFieldPointingPastTheEndIsRejected) {
  auto bytes = to_cdr(small_image());
  ASSERT_TRUE(bytes);
  auto corrupt = bytes.value();
  // The frame_id string length sits right after the 8-byte stamp: claim 1 GiB.
  corrupt[4 + 8] = 0x00, corrupt[4 + 9] = 0x00, corrupt[4 + 10] = 0x00, corrupt[4 + 11] = 0x40;
  auto decoded = from_cdr<msg::Image>(corrupt);
  ASSERT_FALSE(decoded);
  EXPECT_THAT(decoded.error(), HasSubstr("not a valid sensor_msgs::msg::dds_::Image_"));
}

TEST(Cdr, UnknownEncapsulationAndShortInputAreRejected) {
  const std::vector<std::uint8_t> short_input{0, 1};
  EXPECT_THAT(from_cdr<msg::Image>(short_input).error(), HasSubstr("no encapsulation header"));
  const std::vector<std::uint8_t> xml{'<', 'x', 'm', 'l', '>', 0, 0, 0};
  EXPECT_THAT(from_cdr<msg::Image>(xml).error(), HasSubstr("unsupported encapsulation"));
}

TEST(Cdr, ADecodedSampleIsValidatedLikeAReceivedOne) {
  msg::Image bad = small_image();
  bad.data.resize(5);  // no longer step x height
  auto bytes = to_cdr(bad);
  ASSERT_TRUE(bytes);
  auto decoded = from_cdr<msg::Image>(bytes.value());
  ASSERT_FALSE(decoded);
  EXPECT_THAT(decoded.error(), HasSubstr("needs 18"));
}


// PoseStamped in XCDR2 big-endian: stamp, frame_id "", then 7 doubles, which XCDR2 aligns to 4.
std::vector<std::uint8_t> xcdr2_be_pose(std::size_t payload_bytes) {
  std::vector<std::uint8_t> out{0x00, 0x06, 0x00, 0x00};  // PLAIN_CDR2, big-endian
  auto be32 = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
  };
  be32(7), be32(1), be32(1);  // sec, nanosec, frame_id length (its NUL only)
  out.insert(out.end(), {0, 0, 0, 0});  // NUL + padding to 4
  for (int i = 0; i < 7; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(i == 6 ? 1.0 : 0.5 * i);
    be32(static_cast<std::uint32_t>(bits >> 32)), be32(static_cast<std::uint32_t>(bits));
  }
  out.resize(4 + payload_bytes);
  return out;
}

TEST(Cdr, AnXcdr2SampleWhoseLastDoubleRunsPastTheEndIsRejected) {
  auto whole = from_cdr<msg::PoseStamped>(xcdr2_be_pose(72));
  ASSERT_TRUE(whole) << whole.error();
  EXPECT_EQ(whole.value().header.stamp.sec, 7);
  EXPECT_DOUBLE_EQ(whole.value().pose.position.y, 0.5);
  EXPECT_DOUBLE_EQ(whole.value().pose.orientation.w, 1.0);
  // Cyclone's normalizer accepts this one (3 bytes short) and swaps past the end: refused here.
  for (std::size_t n : {69U, 70U, 71U}) {
    auto cut = from_cdr<msg::PoseStamped>(xcdr2_be_pose(n));
    ASSERT_FALSE(cut) << n;
    EXPECT_THAT(cut.error(), HasSubstr("runs past the end")) << n;
  }
}

}  // namespace
}  // namespace superion::transport
