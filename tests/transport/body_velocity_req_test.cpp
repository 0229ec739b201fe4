// The COLA2-style body velocity request: its CDR is the ROS 2 layout of BodyVelocityReq.msg
// (written out by hand here), it round-trips, it is validated, and it crosses DDS (domain 105).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>

#include "superion/transport/cdr.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/topics.h"
#include "superion/transport/type_names.h"
#include "superion/transport/validation.h"
#include "superion/transport/writer.h"

namespace superion::transport {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

msg::BodyVelocityReq request() {
  msg::BodyVelocityReq r;
  r.header = {{7, 500}, "base_link"};
  r.goal = {"ibvs", 10};
  r.twist.linear = {0.25, -0.5, 0.125};
  r.twist.angular = {0, 0, 0.75};
  r.disable_axis = {false, false, false, true, true, false};
  return r;
}

// Little-endian XCDR1, alignment counted from after the 4-byte encapsulation header.
class Cdr {
 public:
  void align(std::size_t n) {
    while (bytes_.size() % n != 0) bytes_.push_back(0);
  }
  template <class T>
  void put(T v) {
    align(sizeof(T));
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  std::vector<std::uint8_t> with_header() const {
    const std::size_t padding = (4 - bytes_.size() % 4) % 4;
    std::vector<std::uint8_t> out{0x00, 0x01, 0x00, static_cast<std::uint8_t>(padding)};
    out.insert(out.end(), bytes_.begin(), bytes_.end());
    out.resize(out.size() + padding, 0);
    return out;
  }

 private:
  std::vector<std::uint8_t> bytes_;
};

TEST(BodyVelocityReq, SerializesAsTheRos2LayoutOfItsMsgDefinition) {
  Cdr c;
  c.put<std::int32_t>(7);  // header.stamp
  c.put<std::uint32_t>(500);
  c.put_string("base_link");
  c.put_string("ibvs");  // goal
  c.put<std::uint32_t>(10);
  for (double v : {0.25, -0.5, 0.125, 0.0, 0.0, 0.75}) c.put<double>(v);  // twist
  for (std::uint8_t b : {0, 0, 0, 1, 1, 0}) c.put<std::uint8_t>(b);       // disable_axis
  auto cdr = to_cdr(request());
  ASSERT_TRUE(cdr) << cdr.error();
  EXPECT_EQ(cdr.value(), c.with_header());
  auto back = from_cdr<msg::BodyVelocityReq>(cdr.value());
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back.value(), request());
  EXPECT_EQ(type_name<msg::BodyVelocityReq>(), "superion_msgs::msg::dds_::BodyVelocityReq_");
}

TEST(BodyVelocityReq, ValidationRejectsNoRequesterAndNonFiniteTwists) {
  EXPECT_TRUE(validate(request()));
  auto r = request();
  r.goal.requester.clear();
  EXPECT_THAT(validate(r).message(), HasSubstr("goal.requester"));
  r = request();
  r.twist.angular.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(validate(r).message(), HasSubstr("not finite"));
  r = request();
  r.goal.requester = std::string(65, 'x');
  EXPECT_THAT(to_cdr(r).error(), HasSubstr("goal.requester: 65 characters, at most 64"));
}

TEST(BodyVelocityReq, CrossesDdsAndABadSampleIsDropped) {
  Participant participant(105, "body_velocity_req_test");
  Writer<msg::BodyVelocityReq> writer(participant, topics::kAuvBodyVelocityRequest, Qos::reliable_stream());
  Reader<msg::BodyVelocityReq> reader(participant, topics::kAuvBodyVelocityRequest, Qos::reliable_stream());
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  auto bad = request();
  bad.twist.linear.x = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(writer.write(bad));
  ASSERT_TRUE(writer.write(request()));
  std::vector<Sample<msg::BodyVelocityReq>> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    reader.wait(100ms);
    reader.take(got);
  }
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].data, request());
  EXPECT_EQ(reader.rejected_count(), 1U);
}

}  // namespace
}  // namespace superion::transport
