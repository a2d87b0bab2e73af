<?xml version="1.0" encoding="UTF-8" ?>
<!--
  UDPv4 only: what crosses a network (drone to ground station, Wi-Fi). Also usable on one host
  to test the network path. Socket buffers of 4 MiB take a burst of depth-image fragments
  (an 814 KB image is 13 datagrams of 64 KB); the kernel caps them at net.core.rmem_max /
  wmem_max, which tools/setup raises (see deploy/README.md). Never send raw depth over Wi-Fi:
  best effort loses the whole sample when one fragment is lost.
  Selected with dds_profile udp / KESTREL_DDS_PROFILE=udp. It defines no "kestrel_local"
  participant, so host-local topics (depth images) go through the one UDP participant too.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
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
          <transport_id>kestrel_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
