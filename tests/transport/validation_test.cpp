// Validation of superion's own message types: what a reader drops before anything uses it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "superion/transport/validation.h"

namespace superion::transport {
namespace {

using ::testing::HasSubstr;

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

msg::OperatorCommand roi_command() {
  msg::OperatorCommand c;
  c.header = {{100, 200}, "camera"};
  c.command_id = 17;
  c.issuer = "console@ops";
  c.target_role = "auv";
  c.kind = msg::CommandKind::select_roi;
  c.roi = {10.0F, 20.0F, 64.0F, 48.0F};
  c.roi_frame_stamp = {99, 5};
  return c;
}

msg::TrackState tracking_state() {
  msg::TrackState s;
  s.mode = msg::TrackMode::track;
  s.corners = {{{1, 2}, {30, 2}, {30, 40}, {1, 40}}};
  return s;
}

// --- OperatorCommand ------------------------------------------------------------------------------
TEST(OperatorCommandValidation, ValidCommandsPass) {
  EXPECT_TRUE(validate(roi_command()));
  for (const auto kind : {msg::CommandKind::engage_servo, msg::CommandKind::disengage_servo,
                          msg::CommandKind::estop, msg::CommandKind::reset,
                          msg::CommandKind::confirm_grasp, msg::CommandKind::reject_grasp}) {
    msg::OperatorCommand c = roi_command();
    c.kind = kind;
    c.roi = {kNaNf, -1, 0, 0};  // the ROI matters only to select_roi
    EXPECT_TRUE(validate(c)) << static_cast<int>(kind);
  }
  msg::OperatorCommand model = roi_command();
  model.kind = msg::CommandKind::select_model;
  model.model_id = "valve_handle_v2";
  EXPECT_TRUE(validate(model));
}

TEST(OperatorCommandValidation, UnknownKindIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.kind = static_cast<msg::CommandKind>(42);
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("kind 42 is unknown"));
  EXPECT_THAT(s.message(), HasSubstr("17"));  // the command id
}

TEST(OperatorCommandValidation, EmptyIssuerIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.issuer.clear();
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("no issuer"));
}

TEST(OperatorCommandValidation, SelectRoiWithNegativeOriginIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.roi.x = -1.0F;
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("ROI"));
}

TEST(OperatorCommandValidation, SelectRoiWithNegativeSizeIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.roi.height = -5.0F;
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("ROI"));
}

TEST(OperatorCommandValidation, SelectRoiWithZeroSizeIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.roi.width = 0.0F;
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("positive size"));
}

TEST(OperatorCommandValidation, SelectRoiWithNaNIsRejected) {
  for (int field = 0; field < 4; ++field) {
    msg::OperatorCommand c = roi_command();
    float* values[4] = {&c.roi.x, &c.roi.y, &c.roi.width, &c.roi.height};
    *values[field] = kNaNf;
    const Status s = validate(c);
    ASSERT_FALSE(s) << "field " << field;
    EXPECT_THAT(s.message(), HasSubstr("finite"));
  }
}

TEST(OperatorCommandValidation, SelectModelWithoutModelIdIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.kind = msg::CommandKind::select_model;
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("no model_id"));
}

TEST(OperatorCommandValidation, BadStampIsRejected) {
  msg::OperatorCommand c = roi_command();
  c.header.stamp.nanosec = 1'000'000'000U;
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("nanosec"));
}

// --- TrackState -----------------------------------------------------------------------------------
TEST(TrackStateValidation, ValidStatePasses) {
  EXPECT_TRUE(validate(tracking_state()));
  EXPECT_TRUE(validate(msg::TrackState{}));  // detect, corners zero
}

TEST(TrackStateValidation, UnknownModeIsRejected) {
  msg::TrackState s = tracking_state();
  s.mode = msg::TrackMode::hold;
  EXPECT_TRUE(validate(s));
  s.mode = static_cast<msg::TrackMode>(4);
  const Status st = validate(s);
  ASSERT_FALSE(st);
  EXPECT_THAT(st.message(), HasSubstr("mode 4 is unknown"));
}

TEST(TrackStateValidation, NonFiniteCornerWhenTrackingIsRejected) {
  msg::TrackState s = tracking_state();
  s.corners[2].y = std::numeric_limits<float>::infinity();
  const Status st = validate(s);
  ASSERT_FALSE(st);
  EXPECT_THAT(st.message(), HasSubstr("corner is not finite"));

  s.mode = msg::TrackMode::detect;
  EXPECT_FALSE(validate(s));
  s.mode = msg::TrackMode::hold;  // a held box is a box: its corners must be finite too
  EXPECT_FALSE(validate(s));
}

TEST(TrackStateValidation, NonFiniteCornerWhenLostIsAccepted) {
  msg::TrackState s = tracking_state();
  s.mode = msg::TrackMode::lost;
  for (auto& c : s.corners) c = {kNaNf, kNaNf};
  EXPECT_TRUE(validate(s));
}

// --- RecognitionState -----------------------------------------------------------------------------
TEST(RecognitionStateValidation, NonFinitePoseWhenDetectedIsRejected) {
  msg::RecognitionState s;
  s.mode = msg::RecognitionMode::detected;
  s.model_id = "valve";
  EXPECT_TRUE(validate(s));

  s.pose.orientation.w = kNaN;
  const Status st = validate(s);
  ASSERT_FALSE(st);
  EXPECT_THAT(st.message(), HasSubstr("pose is not finite"));

  s.mode = msg::RecognitionMode::tracking;
  EXPECT_FALSE(validate(s));
}

TEST(RecognitionStateValidation, NonFinitePoseWhenNotDetectedIsAccepted) {
  msg::RecognitionState s;
  s.mode = msg::RecognitionMode::not_detected;
  s.pose.position.x = kNaN;
  EXPECT_TRUE(validate(s));
}

TEST(RecognitionStateValidation, UnknownModeIsRejected) {
  msg::RecognitionState s;
  s.mode = static_cast<msg::RecognitionMode>(7);
  const Status st = validate(s);
  ASSERT_FALSE(st);
  EXPECT_THAT(st.message(), HasSubstr("mode 7 is unknown"));
}

// --- VehicleNavigation, TwistStamped, PoseStamped -------------------------------------------------
TEST(NavigationValidation, NaNPoseIsRejected) {
  msg::VehicleNavigation nav;
  nav.vehicle = "auv-1";
  EXPECT_TRUE(validate(nav));  // altitude NaN (unknown) is fine

  nav.pose.position.z = kNaN;
  const Status s = validate(nav);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("navigation: pose is not finite"));
}

TEST(TwistValidation, InfinityIsRejected) {
  msg::TwistStamped twist;
  twist.twist.linear = {0.1, 0.0, -0.2};
  EXPECT_TRUE(validate(twist));

  twist.twist.angular.z = kInf;
  const Status s = validate(twist);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("twist: not finite"));

  twist.twist.angular.z = 0.0;
  twist.twist.linear.x = -kInf;
  EXPECT_FALSE(validate(twist));
}

TEST(PoseValidation, NaNPoseIsRejected) {
  msg::PoseStamped pose;
  EXPECT_TRUE(validate(pose));
  pose.pose.orientation.x = kNaN;
  const Status s = validate(pose);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.message(), HasSubstr("pose: not finite"));
}

// --- others ---------------------------------------------------------------------------------------
TEST(OtherValidation, IbvsAndRangeLimits) {
  msg::IbvsState ibvs;
  ibvs.saturated_axes = msg::kAxisSurge | msg::kAxisYaw;
  EXPECT_TRUE(validate(ibvs));
  ibvs.saturated_axes = 64;
  EXPECT_THAT(validate(ibvs).message(), HasSubstr("saturated_axes"));
  ibvs.saturated_axes = 0;
  ibvs.velocity.linear.y = kNaN;
  EXPECT_THAT(validate(ibvs).message(), HasSubstr("velocity is not finite"));

  msg::Range range;
  range.radiation_type = msg::Range::kInfrared;
  EXPECT_TRUE(validate(range));
  range.radiation_type = 2;
  EXPECT_THAT(validate(range).message(), HasSubstr("radiation_type 2"));
}

TEST(OtherValidation, HeartbeatAndAckCheckTheStamp) {
  msg::Heartbeat hb;
  EXPECT_TRUE(validate(hb));
  hb.header.stamp.nanosec = 2'000'000'000U;
  EXPECT_THAT(validate(hb).message(), HasSubstr("nanosec"));

  msg::CommandAck ack;
  EXPECT_TRUE(validate(ack));
  ack.header.stamp.nanosec = 1'000'000'000U;
  EXPECT_FALSE(validate(ack));
}

}  // namespace
}  // namespace superion::transport
