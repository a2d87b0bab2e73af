<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Kestrel's default DDS profile: shared memory between processes on one host, UDPv4 to others.

  The shared-memory segment is the writer's: every sample a process publishes is placed in its
  own segment until all readers are done with it. Fast DDS's default segment (512 KiB) is smaller
  than one 848x480 16-bit depth image (814 KB), so Kestrel sizes it for the depth publisher's history
  (keep last 5) plus the history of every depth reader (5 each), ~15 frames = 12 MB, with room to spare.
  Pages are committed only when touched, so processes that publish only small samples pay little.
  maxMessageSize above one frame lets a depth image cross in one piece instead of 13 fragments.
  Selected with no flag, or explicitly with dds_profile shm / KESTREL_DDS_PROFILE=shm.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>kestrel_shm</transport_id>
        <type>SHM</type>
        <segment_size>33554432</segment_size>
        <port_queue_capacity>512</port_queue_capacity>
        <maxMessageSize>4194304</maxMessageSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>kestrel_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="kestrel">
      <rtps>
        <userTransports>
          <transport_id>kestrel_shm</transport_id>
          <transport_id>kestrel_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
