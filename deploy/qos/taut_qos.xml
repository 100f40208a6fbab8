<?xml version="1.0" encoding="UTF-8"?>
<!--
  Taut QoS profiles for Fast DDS 2.9 (Debian 12). Chosen by name from the code
  (common/dds/topics.hpp); edit here to retune a deployment without a rebuild.
  Every duration below is sim time at warp 1; the runtime divides deadlines and
  liveliness leases by the time warp.

  Deadline margin: deadline = 1.5 x the nominal period. Fast DDS 2.9 truncates deadline
  timers to whole milliseconds, so a deadline equal to the period (66.7 ms at 15 Hz)
  reports a miss on every sample; 1.5 x leaves half a period for jitter and still flags
  one dropped cycle. tests/unit/test_qos_profiles.cpp holds every profile to this rule.

  Liveliness: MANUAL_BY_TOPIC (each write asserts it). AUTOMATIC reports a dead writer in
  another process only at the participant lease in 2.9 (Fast DDS issue 4373). The lease
  of a 15-20 Hz stream is 500 ms (7-10 periods: a stalled or killed writer is noticed
  within half a second, scheduler hiccups on two busy cores are not).

  Participant lease 3 s, announced every 1 s: a crashed process is dropped within ~3 s.

  Repair window: every writer keeps at least 0.5 s of its samples (at warp 1; warp W
  shortens it to 0.5/W s). The recorder reads over loopback UDP, where a large sample's
  fragment can be dropped by a full socket buffer; a reliable writer can only repair a
  sample it still holds, and KEEP_LAST overwrites the oldest without waiting. With a
  2-sample ObstacleMap history, one map in ~5,000 was lost to the recording at warp 4.
  Readers keep few samples: the components only want the newest.

  Repair speed: reliable delivery is in order, so a reader holds every later sample back
  until a lost one is repaired, and the repair starts at the writer's next heartbeat. Fast
  DDS's default heartbeat of 3 s turned each lost packet into seconds of silence (at 10 %
  loss the autopilot lived in SAFE_HOLD). Each stream's heartbeat is at most half the
  deadline's margin over the period (12 ms at 20 Hz, 16 ms at 15 Hz, 100 ms for Health and
  the goal), so one repair still fits in the deadline; it is divided by the warp like the
  deadlines, but never below 5 ms. NACK and heartbeat responses wait 1 ms (default 5 ms),
  wall time. Those heartbeats cost CPU: the whole system at warp 1 went from 12-15 % to
  22-28 % of one core. So the one-host profile (taut.participant), whose components talk
  over shared memory, which does not drop packets, sets the participant property
  taut.heartbeat_period_s to 3 (Fast DDS's default) for all its writers; the UDP and
  network profiles keep the fast heartbeats (docs/results-faults.md has the measurements).

  Data sharing is OFF on every endpoint. With it on (Fast DDS picks it for bounded types
  like VehicleState), a writer may not reuse a sample until every known reader released
  it, KEEP_LAST or not (Fast DDS issue 1782): a SIGKILLed reader froze taut-vehicle's
  writes until the participant lease dropped it, 3 s without VehicleState for everyone.
  Shared memory still carries the data, copied once per reader.

  Discovery stays on this host (127.0.0.1 initial peers, loopback-only UDP, shared
  memory for data): nothing is sent to multicast or to other interfaces. Multi-host
  deployments use the discovery-server profiles (see README, "Several machines").
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>taut.shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
      <!-- Loopback UDP: the recorder's only transport, and the components' second (beside
           shared memory; they send to the recorder over it). 4 MiB socket buffers (about 30 sonar images;
           the kernel caps them at net.core.rmem_max and wmem_max): with the default 208 KiB
           one late wake-up of the recorder's receive thread at warp 10 overflowed the socket
           and dropped fragments the writers no longer held (5 samples lost in one run). -->
      <transport_descriptor>
        <transport_id>taut.udp.loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
      <!-- UDP on every interface, for taut.participant.lan.udp. -->
      <transport_descriptor>
        <transport_id>taut.udp.any</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: every process on one host. -->
    <participant profile_name="taut.participant" is_default_profile="true">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property><name>taut.heartbeat_period_s</name><value>3</value></property>
          </properties>
        </propertiesPolicy>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>taut.shm</transport_id>
          <transport_id>taut.udp.loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- The same, without shared memory: UDP on loopback only (fault-injection campaigns,
         or when another Fast DDS build on the host breaks the shared-memory transport). -->
    <participant profile_name="taut.participant.udp">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>taut.udp.loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- Several machines on one network: Fast DDS's builtin transports (shared memory and
         UDP on every interface) and SIMPLE discovery over multicast. Select it with
         the participant-profile option (or TAUT_PARTICIPANT_PROFILE) set to taut.participant.lan on every
         process. Where multicast does not pass, point every process at a discovery server
         instead: ROS_DISCOVERY_SERVER=IP:PORT with this profile (Fast DDS turns the
         participants into its clients), and run `fast-discovery-server -i 0 -l IP -p PORT`. -->
    <participant profile_name="taut.participant.lan">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Several machines over UDP only (no shared memory, even between processes that share
         a host's /dev/shm, e.g. network namespaces), for the discovery server: every process
         gets ROS_DISCOVERY_SERVER=IP:PORT (taut launch sets it in server mode). -->
    <participant profile_name="taut.participant.lan.udp">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>taut.udp.any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- The discovery server `taut launch` runs in server mode (fast-discovery-server -x
         taut.discovery_server@THIS_FILE): UDP only, like its clients; its role, address and
         port come from its command line. -->
    <participant profile_name="taut.discovery_server">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>taut.udp.any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- ===== Topics. Writer and reader profiles share the topic's profile name. ===== -->

    <!-- VehicleState, 20 Hz: period 50 ms, deadline 75 ms. -->
    <data_writer profile_name="taut.vehicle_state">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>75000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>12000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.vehicle_state">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>75000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- SonarImage, 15 Hz: period 66.7 ms, deadline 100 ms. Large samples: the readers keep
         only the newest 2; the writer keeps 8 (1 MB), so a reliable recorder that fell
         behind for up to half a second (at warp 1; 130 ms at warp 4) is repaired, not lost. -->
    <data_writer profile_name="taut.sonar_image">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>16000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.sonar_image">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- ObstacleMap, 15 Hz: period 66.7 ms, deadline 100 ms. -->
    <data_writer profile_name="taut.obstacle_map">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>16000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.obstacle_map">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- PlannedPath, 15 Hz: period 66.7 ms, deadline 100 ms. -->
    <data_writer profile_name="taut.planned_path">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>16000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.planned_path">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- ActuatorCommand, 20 Hz: period 50 ms, deadline 75 ms. Written on each VehicleState
         and on each PlannedPath as well, so about 36 Hz in flight: 24 samples hold 0.67 s for
         repair (10 held 0.28 s, 70 ms of wall time at warp 4: a 112 ms host stall during a
         repair at 10 % loss cost the recorder 4 commands, CI at d7a4fc3). -->
    <data_writer profile_name="taut.actuator_command">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>75000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>24</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>12000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.actuator_command">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>75000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- MissionGoal: event-driven, no deadline; the last goal is kept for late joiners. -->
    <data_writer profile_name="taut.mission_goal">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>AUTOMATIC</kind></liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.mission_goal">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>AUTOMATIC</kind></liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- Contact: event-driven reports (an AIS receiver, another vehicle, `taut contact`), no
         deadline and volatile: a report older than its timeout is forgotten anyway, and a
         reader that joins late has the next one within a report period. The depth holds a
         burst of one report per contact for 64 contacts. -->
    <data_writer profile_name="taut.contacts">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind></liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.contacts">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind></liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- Health, 1 Hz: deadline 1.5 s, lease 3 s; the last sample of each component is
         kept for late joiners (`taut health`). -->
    <data_writer profile_name="taut.health">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>1</sec><nanosec>500000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>3</sec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>1000000</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="taut.health">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>1</sec><nanosec>500000000</nanosec></period></deadline>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>3</sec></lease_duration>
        </liveliness>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <!-- Monitoring tools (`taut topic echo|hz`, recorders): accept every writer whatever
         its QoS (best effort, volatile, no deadline, automatic liveliness). -->
    <data_reader profile_name="taut.monitor">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- Recorders (`taut run`): reliable, so a sample the writer still holds is repaired
         instead of lost, with a deep history so a slow disk write does not drop samples;
         volatile, so it matches every writer. -->
    <data_reader profile_name="taut.recorder">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
    <!-- The recorder's MissionGoal reader: durable, so a goal sent before the recorder matched
         its writer (DDS Security's handshakes can take seconds) is still recorded once it does:
         the writer keeps it for late joiners. -->
    <data_reader profile_name="taut.recorder.durable">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- `taut health`: like taut.monitor, but reliable and durable, so the last Health of
         every component arrives at once. -->
    <data_reader profile_name="taut.monitor.durable">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>1000000</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
  </profiles>
</dds>
