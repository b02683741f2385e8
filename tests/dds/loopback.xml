<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 configuration for tests and local runs: loopback only, no multicast, no shared
     memory. Peers are found by unicast on the well-known ports of participant indexes 0..40 (hence
     ParticipantIndex auto: without it 0.10.2 picks random ports and unicast discovery never matches).
     The domain tag is opt-in: SEATPAN_DDS_TAG unset or empty announces none, so every DDSI peer on the
     domain (Fast DDS, RTI, OpenDDS, which send no tag) is discovered. Set, it isolates concurrent runs on
     one domain (a Cyclone peer with another tag, or with none, is ignored); the tests set it per run. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1" multicast="false"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <SharedMemory><Enable>false</Enable></SharedMemory>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers><Peer Address="127.0.0.1"/></Peers>
      <Tag>${SEATPAN_DDS_TAG:-}</Tag>
    </Discovery>
    <Tracing><Verbosity>warning</Verbosity><OutputFile>stderr</OutputFile></Tracing>
  </Domain>
</CycloneDDS>
