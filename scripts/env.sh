# Source this to use the stack from a shell:  source scripts/env.sh
# Puts the venv (the ROS 2 prefix here) and the built workspace on the paths, as `source /opt/ros/jazzy/setup.bash`
# followed by `source install/setup.bash` would on a robot with ROS 2 installed.
_prom_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export VIRTUAL_ENV=$_prom_root/.venv
export PATH=$VIRTUAL_ENV/bin:$PATH
export RMW_IMPLEMENTATION=${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}
export MUJOCO_GL=${MUJOCO_GL:-egl}
# Fast DDS: a 16 MB shared-memory segment per process, and the stack gives camera_replay fastdds_camera.xml's 64 MB,
# which holds 24 whole 1280×720 images (src/prom_bringup/config/ says why); 2.x (Jazzy) reads the FASTRTPS_ name,
# 3.x the FASTDDS_ one. A profile of your own wins. Not where /dev/shm is small (a container's 64 MB): a full
# segment there is a crash.
if [ -z "${FASTRTPS_DEFAULT_PROFILES_FILE:-}" ] && \
   [ "$(df --output=avail -k /dev/shm 2>/dev/null | tail -n 1 | tr -d ' ')" -ge 1048576 ] 2>/dev/null; then
  export FASTRTPS_DEFAULT_PROFILES_FILE=$_prom_root/src/prom_bringup/config/fastdds.xml
fi
if [ -n "${FASTRTPS_DEFAULT_PROFILES_FILE:-}" ]; then
  export FASTDDS_DEFAULT_PROFILES_FILE=${FASTDDS_DEFAULT_PROFILES_FILE:-$FASTRTPS_DEFAULT_PROFILES_FILE}
fi
if [ -f "$_prom_root/ros2_ws/install/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$_prom_root/ros2_ws/install/setup.bash"
fi
# The wheels do not set AMENT_PREFIX_PATH; the venv is the ROS prefix (message packages, rmw, ament index).
case ":${AMENT_PREFIX_PATH:-}:" in
  *":$VIRTUAL_ENV:"*) ;;
  *) export AMENT_PREFIX_PATH=${AMENT_PREFIX_PATH:+$AMENT_PREFIX_PATH:}$VIRTUAL_ENV ;;
esac
unset _prom_root
