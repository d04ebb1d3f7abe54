<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS transports for the stack's nodes on one machine (scripts/env.sh exports this file as
  FASTRTPS_DEFAULT_PROFILES_FILE for Fast DDS 2.x, Jazzy's, and FASTDDS_DEFAULT_PROFILES_FILE for 3.x, unless they
  are set already).

  Fast DDS's default shared-memory segment is 512 KB per participant, too small for a camera image. Every
  participant fills its whole segment in /dev/shm, so this profile's 16 MB is what the nodes that publish no large
  images get (prom_predictor, mpc_planner, prom_sim's 320×240 frames). A camera that publishes 1280×720 frames needs
  fastdds_camera.xml (64 MB): the stack gives it to camera_replay where this file is exported, and on a robot it goes
  into the camera driver's shell. UDPv4 stays for peers on other machines.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>prom_shm</transport_id>
        <type>SHM</type>
        <segment_size>16777216</segment_size>   <!-- 16 MB -->
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>prom_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="prom_nodes" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>prom_shm</transport_id>
          <transport_id>prom_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
