<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS transports for a camera's process on one machine: the stack starts camera_replay with this file as
  FASTRTPS_DEFAULT_PROFILES_FILE (Fast DDS 2.x, Jazzy's) and FASTDDS_DEFAULT_PROFILES_FILE (3.x) where the shell
  exports fastdds.xml, the other nodes' profile. On a robot, export it in the camera driver's shell.

  Fast DDS's default shared-memory segment is 512 KB per participant. A 1280×720 bgr8 image is 2.7 MB, so it cannot
  sit whole in the writer's segment, and a best-effort (sensor-data) subscriber loses many frames: 172 of 300
  arrived at 30 Hz with nothing else running (scripts/bench/large_images.py, docs/results/large_images.json). A
  segment of 16 MB holds five such frames, and 300 of 300 arrived there. But a subscriber that falls more than five
  frames behind has frames it has not taken yet overwritten by the writer, unseen and uncounted: 4 of 12 short runs
  of scripts/bench/end_to_end.py at 1280×720 bgr8 (150 and 300 frames each) lost the stream's first 2 images,
  which reached the predictor ~200 ms late. 64 MB holds 24 (0.8 s at 30 Hz): 0 of 14 such runs lost any.
  The segment belongs to the publishing process, so only the camera's needs to be this large; each participant
  fills its whole segment in /dev/shm (four of these took 271 MB there), which is why the other nodes keep
  fastdds.xml's 16 MB. UDPv4 stays for peers on other machines.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>prom_shm</transport_id>
        <type>SHM</type>
        <segment_size>67108864</segment_size>   <!-- 64 MB -->
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>prom_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="prom_camera" is_default_profile="true">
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
