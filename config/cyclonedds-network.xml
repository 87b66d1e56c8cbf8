<?xml version="1.0" encoding="UTF-8"?>
<!-- naoxcs between machines (a robot on WiFi, a lab network, next to ROS 2 nodes such as
     naoqi_driver), tuned for lockstep request/answer traffic on a link that loses, delays and
     reorders datagrams.
     - No discovery tag: an untagged ROS node never discovers a tagged participant.
     - The interface that reaches the robot from NAOXCS_DDS_INTERFACE (a name such as wlan0 or an
       address; unset: Cyclone picks one). NetworkInterfaceAddress is deprecated in Cyclone 0.10
       (it says so at start-up) but, unlike Interfaces/NetworkInterface, takes "auto".
     - Multicast discovery on. For networks that drop multicast, add the robot's (or the driver
       host's) address as a unicast peer by appending a fragment to CYCLONEDDS_URI, e.g.
         CYCLONEDDS_URI="file://$PWD/config/cyclonedds-network.xml,<Discovery><Peers><Peer address='192.168.1.12'/></Peers></Discovery>"
     - Socket receive buffer: Cyclone's default asks for 1 MB and goes on with what the kernel
       gives (net.core.rmem_max, 208 KB on a default Debian kernel); a QVGA rgb8 frame is
       230400 bytes. Raise rmem_max on the robot's computer for several frames in flight.
     docs/performance.md and docs/reliability.md have the figures that chose the timing values. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <NetworkInterfaceAddress>${NAOXCS_DDS_INTERFACE:-auto}</NetworkInterfaceAddress>
      <AllowMulticast>default</AllowMulticast>
      <!-- One RTPS message per IP packet: a lost packet costs one fragment, not a 14 KB
           message of ten, and a resend is one packet. -->
      <MaxMessageSize>1400B</MaxMessageSize>
      <FragmentSize>1280B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <!-- A client started while the link is down, or a restarted server, is found within a
           second of the link returning instead of at the next 30 s announcement. -->
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <Internal>
      <!-- A lost last fragment of an answer is noticed at the writer's next heartbeat and asked
           for at once: a lockstep step waits for that, so both are milliseconds, not 100 ms. -->
      <HeartbeatInterval min="2ms" minsched="5ms" max="50ms">5ms</HeartbeatInterval>
      <NackDelay>0ms</NackDelay>
      <AutoReschedNackDelay>20ms</AutoReschedNackDelay>
    </Internal>
  </Domain>
</CycloneDDS>
