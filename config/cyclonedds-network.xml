<?xml version="1.0" encoding="UTF-8"?>
<!-- naoxcs on a real network, next to ROS 2 nodes such as naoqi_driver: no discovery tag (an
     untagged ROS node never discovers a tagged participant), the interface that reaches the robot
     from NAOXCS_DDS_INTERFACE (a name such as wlan0 or an address; unset: Cyclone picks one),
     multicast discovery on. For networks that drop multicast, add the robot's (or driver host's)
     address as a unicast peer by appending a fragment to CYCLONEDDS_URI, e.g.
       CYCLONEDDS_URI="file://$PWD/config/cyclonedds-network.xml,<Discovery><Peers><Peer address='192.168.1.12'/></Peers></Discovery>"
     A QVGA rgb8 frame is 320 x 240 x 3 = 230400 bytes, about 4 UDP datagrams' worth of fragments
     arriving back to back at 10 fps; the socket receive buffer holds several frames so that a
     burst is not dropped by the kernel before Cyclone reads it.
     NetworkInterfaceAddress is deprecated in Cyclone 0.10 (it says so at start-up) but, unlike
     Interfaces/NetworkInterface, takes "auto" when NAOXCS_DDS_INTERFACE is unset. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <NetworkInterfaceAddress>${NAOXCS_DDS_INTERFACE:-auto}</NetworkInterfaceAddress>
      <AllowMulticast>default</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="2MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
