# The planner's nominal velocity plan: the controls it intends to drive, one per plan step, from header.stamp on.
# An ego-motion-aware predictor reads it as the robot's future motion (nav_msgs/Path on mpc/plan holds the poses).
#
# header.stamp    = when the plan was made (the planner's clock); step k covers
#                   [header.stamp + k * step, header.stamp + (k + 1) * step).
# header.frame_id = the robot frame the velocities are in (base_link).
std_msgs/Header header

# Duration of each plan step (the planner's model_dt, e.g. 0.1 s).
builtin_interfaces/Duration step

# Forward speed (m/s) and turn rate (rad/s, counter-clockwise positive) of each step, in order; equal lengths.
# linear_x[0], angular_z[0] is the command published on cmd_vel with this plan. All zeros while the robot is held
# (no fresh prediction, goal reached, warming up).
float32[] linear_x
float32[] angular_z

# header.stamp of the prom_msgs/Prediction this plan was made from (the newest the planner accepted), so that a
# command can be traced to the camera frames behind it; zero when the plan is a stop made from none (held: stale,
# warming up, goal reached).
builtin_interfaces/Time prediction_stamp
