# One PROM-Net prediction: the next N frames the camera is expected to see, plus the encoder state.
#
# header.stamp    = stamp of the newest input frame the prediction was made from (copied, not "now"),
#                   so consumers can associate the prediction with the camera frame it extends.
# header.frame_id = the camera's optical frame (copied from the input images).
std_msgs/Header header

# Time between consecutive predicted frames (the model's frame period, e.g. 0.1 s for a 10 Hz model).
# frames[k] shows the scene at header.stamp + (k + 1) * frame_period.
builtin_interfaces/Duration frame_period

# The predicted frames in time order, oldest first; len(frames) is the model's horizon (10 for the shipped model).
# Each is a complete sensor_msgs/Image (mono8 for the grey model, rgb8 for the RGB one) at the model's frame size;
# each frame's header.stamp is the time it predicts.
sensor_msgs/Image[] frames

# The encoder's state after the last input frame, row-major float32, the representation handed to the controller.
# latent_shape gives its dimensions, outermost first (channels, height, width), e.g. [32, 8, 8];
# len(latent) == product(latent_shape).
# A predictor without a model (prom_predictor's backend:=optical_flow) has no latent: latent_shape = [] and
# latent = [] (the empty shape holds no value here, not one); mpc_planner takes such predictions whatever its
# `latent_shape` parameter says.
float32[] latent
uint32[] latent_shape

# Identity of the model that produced this prediction: the model card's id (name and weight hash), or the
# backend's name (e.g. optical_flow) where no model is used.
string model_id

# Stamps of the input frames the prediction was made from, oldest first (len = the model's n_in).
# Lets a consumer check the input spacing and pair predictions with the frames they extrapolate.
builtin_interfaces/Time[] input_stamps

# The robot's motion the prediction was conditioned on, for a model conditioned on it (its model card's
# `conditioning`); empty for a model without conditioning (and for backend:=optical_flow).
# (len(input_stamps) + len(frames)) rows of (v, w), row-major: v forward in m/s, w counter-clockwise in rad/s, both
# in the robot frame (base_link, REP-103). Rows 0 .. n_in-1: the odometry at each input frame (input_stamps[i]);
# rows n_in .. n_in+n_out-1: the planned velocity on the way to each predicted frame (frames[k]), from the newest
# prom_msgs/VelocityPlan resampled to the frame period. Rows the predictor had nothing for (no odometry near that
# frame, no fresh plan) are zeros: the robot taken as standing, which its /diagnostics count.
# Non-empty motion means the predicted frames are seen from the poses the planned rows reach, not from the pose at
# header.stamp: mpc_planner then compensates its background for the robot's own motion along them.
float32[] motion

# header.stamp of the prom_msgs/VelocityPlan the planned rows of motion came from; zero when none was used (a model
# without conditioning, or no fresh plan: those rows are then zeros).
builtin_interfaces/Time plan_stamp

# Per frame, whether it is not the model's: the predictor's fallback (fallback_to_copy_last) held the newest input
# frame there (for a model conditioned on motion, that frame warped along the plan) because, on the recent frames,
# copy-last has predicted that horizon better than the model. Always len(frames); all false when the fallback is off.
bool[] held_last
