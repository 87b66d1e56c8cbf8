<?xml version="1.0" encoding="UTF-8"?>
<!-- naoxcs on one machine: loopback only. Multicast is off on lo, so discovery is unicast to
     127.0.0.1; MaxAutoParticipantIndex leaves room for parallel tests. NAOXCS_DDS_TAG (set per test
     process) keeps concurrent tests from discovering each other. -->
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
      <Tag>${NAOXCS_DDS_TAG:-naoxcs}</Tag>
    </Discovery>
  </Domain>
</CycloneDDS>
