# One flag per body-frame degree of freedom (COLA2's cola2_msgs/Bool6Axis).
bool x
bool y
bool z
bool roll
bool pitch
bool yaw
