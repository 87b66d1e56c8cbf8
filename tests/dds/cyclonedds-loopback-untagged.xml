<?xml version="1.0" encoding="UTF-8"?>
<!-- For tests of the naoqi-ros2 backend, which must refuse a tagged configuration: loopback only,
     unicast to 127.0.0.1, no discovery tag. Concurrent test processes are kept apart by their
     domain id instead (naoxcs::testing::IsolateDdsByDomain()). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
