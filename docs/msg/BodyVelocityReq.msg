# COLA2-style body velocity request (cola2_msgs/BodyVelocityReq): what superion-engine publishes
# for a COLA2 vehicle controller with `vehicle_interface: cola2`.
std_msgs/Header header      # stamp: publication time (stale requests are refused); frame_id: base_link
GoalDescriptor goal
geometry_msgs/Twist twist   # body frame, m/s and rad/s
Bool6Axis disable_axis      # true: this request does not control that axis
