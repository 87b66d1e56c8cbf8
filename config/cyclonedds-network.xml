<?xml version="1.0" encoding="UTF-8"?>
<!-- naoxcs between two machines (a robot on WiFi, a lab network): Cyclone tuned for lockstep
     request/answer traffic on a link that loses, delays and reorders datagrams. Combine it with
     what names the network, e.g.
       CYCLONEDDS_URI="file://$PWD/config/cyclonedds-network.xml,<General><Interfaces><NetworkInterface name=\"wlan0\"/></Interfaces></General>"
     docs/performance.md has the figures that chose these values. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <!-- One RTPS message per IP packet: a lost packet costs one fragment, not a 14 KB
           message of ten, and a resend is one packet. -->
      <MaxMessageSize>1400B</MaxMessageSize>
      <FragmentSize>1280B</FragmentSize>
    </General>
    <Discovery>
      <!-- A client started while the link is down, or a restarted server, is found within a
           second of the link returning instead of at the next 30 s announcement. -->
      <SPDPInterval>1s</SPDPInterval>
      <Tag>${NAOXCS_DDS_TAG:-naoxcs}</Tag>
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
