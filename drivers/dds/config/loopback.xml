<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on the loopback interface only, unicast discovery: for tests and single-machine runs.
     Use: CYCLONEDDS_URI=file://<repo>/drivers/dds/config/loopback.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <!-- Each participant on the host takes the next free index (port); ctest runs several at once. -->
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
