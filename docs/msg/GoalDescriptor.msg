# Who asks for a vehicle motion and how much it matters (COLA2's cola2_msgs/GoalDescriptor):
# the vehicle controller follows the request of the highest priority.
string<=64 requester  # node that asks, e.g. "superion-engine/ibvs"
uint32 priority       # COLA2: 10 is normal; higher wins
