<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Kestrel's default DDS profile: shared memory between processes on one host, UDPv4 to others.

  Two participants per process. "kestrel" carries every network topic: shared memory to local
  peers and UDPv4 to other hosts. Fast DDS cuts every sample into pieces no larger than the
  smallest maxMessageSize of a participant's transports, and UDP's is 64 KB, so an 814 KB depth
  image through it would cross even shared memory as 13 fragments (measured here: p50 0.87 ms
  instead of 0.45 ms). Host-local topics (the depth image; topics.def marks them) therefore have
  a participant of their own, "kestrel_local", with shared memory only: one piece per frame,
  and by construction they never leave the host (raw depth is not for Wi-Fi).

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
    <participant profile_name="kestrel_local">
      <rtps>
        <userTransports>
          <transport_id>kestrel_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
