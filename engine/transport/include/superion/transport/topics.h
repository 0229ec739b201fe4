#pragma once
// Every topic of the system: its name (ROS 2 convention, "rt/" prefix), its message type and its
// QoS, in one place. docs/topics.md is the table of these with publishers and subscribers.

#include "superion/transport/qos.h"

namespace superion::transport::topics {

// AUV (alternative view, IBVS)
inline constexpr const char* kAuvImage = "rt/superion/auv/camera/image";             // Image, sensor
inline constexpr const char* kAuvPreview = "rt/superion/auv/camera/preview";         // CompressedImage, sensor
inline constexpr const char* kAuvTrackState = "rt/superion/auv/track_state";         // TrackState, state
inline constexpr const char* kAuvIbvsState = "rt/superion/auv/ibvs_state";           // IbvsState, state
inline constexpr const char* kAuvVelocityCommand = "rt/superion/auv/cmd_vel";        // TwistStamped, sensor
// COLA2 vehicles (vehicle_interface: cola2): BodyVelocityReq, sensor
inline constexpr const char* kAuvBodyVelocityRequest = "rt/superion/auv/controller/body_velocity_req";
inline constexpr const char* kAuvNavigation = "rt/superion/auv/navigation";          // VehicleNavigation, sensor
inline constexpr const char* kAuvAltitude = "rt/superion/auv/altitude";              // Range, sensor

// H-ROV (recognition for grasping)
inline constexpr const char* kHrovCloud = "rt/superion/hrov/cloud";                  // PointCloud2, sensor
inline constexpr const char* kHrovRecognitionState = "rt/superion/hrov/recognition_state";  // RecognitionState, state
inline constexpr const char* kHrovGraspPose = "rt/superion/hrov/grasp_pose";         // PoseStamped, state
inline constexpr const char* kHrovNavigation = "rt/superion/hrov/navigation";        // VehicleNavigation, sensor

// Operator and health
inline constexpr const char* kOperatorCommand = "rt/superion/operator/command";      // OperatorCommand, command
inline constexpr const char* kCommandAck = "rt/superion/operator/command_ack";       // CommandAck, ack
inline constexpr const char* kHeartbeat = "rt/superion/health/heartbeat";            // Heartbeat, state

// Acknowledgements: reliable and transient-local, with room for a burst of commands, so that a
// console that starts late still sees the recent answers.
inline Qos ack_qos() { return Qos::state(64); }

}  // namespace superion::transport::topics
