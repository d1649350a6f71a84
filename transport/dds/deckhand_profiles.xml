<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Deckhand DDS QoS profiles (Fast DDS 2.9 XML). Every Deckhand process loads this one file:
  deckhand::dds::Participant reads $DECKHAND_DDS_PROFILES, else this file in the source tree.
  A user's own process (controller, hardware loop) should load it too, or copy the reader /
  writer QoS it needs: mismatched reliability, deadline or liveliness means no match.

  Timing model the QoS is chosen for: sim_core runs a hard 1 kHz frame (1 ms); every frame it
  publishes VehicleState and expects TireForces for that step before a deadline inside the
  frame. A late sample is useless -- the core has already moved on with the held forces -- so
  frame topics are BEST_EFFORT (no retransmission of stale data, no ACK traffic, write() never
  waits for a slow reader) with KEEP_LAST depth 1 per vehicle (only the newest state counts).
  Over shared memory and loopback a best-effort sample is only lost when a reader's queue
  overflows; lockstep mode, which must not lose answers, uses the deckhand_lockstep_* profiles.

  No allocation after start: histories are PREALLOCATED (all payloads allocated at the
  type's maximum serialized size when the writer/reader is created; every Deckhand type is
  bounded) and resource limits are small and fixed (max_instances = vehicles per domain).

  Keyed topics (every topic but ShipMotion and SimClock): Fast DDS 2.9 turns data-sharing off
  for keyed types (DataWriterImpl::check_datasharing_compatible); they travel through the SHM
  transport instead. bench/dds_pingpong measures both; see transport/dds/README.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>

    <transport_descriptors>
      <!-- UDP on the loopback interface only: discovery and the fallback data path. -->
      <transport_descriptor>
        <transport_id>deckhand_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Initial peers without a port reach participant ids 0..31 on this host
             (default 4): enough for the three processes, stations, recorder and tools. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <!-- Shared memory between processes of this host: the data path. -->
      <transport_descriptor>
        <transport_id>deckhand_shm</transport_id>
        <type>SHM</type>
        <!-- 1 MiB segment per participant: ~1000 VehicleState-sized samples in flight. -->
        <segment_size>1048576</segment_size>
      </transport_descriptor>
      <!-- The recorder's UDP (deckhand_recorder_local): as deckhand_udp_loopback with a 4 MiB
           socket receive buffer (default: net.core.rmem_default, 208 KiB here, about 166
           VehicleState datagrams; Linux caps the request at net.core.rmem_max). Why: see
           deckhand_recorder_local below. -->
      <transport_descriptor>
        <transport_id>deckhand_udp_loopback_recorder</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <!-- UDP on every interface, for the multi-host discovery-server profile. -->
      <transport_descriptor>
        <transport_id>deckhand_udp_network</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!--
      DEFAULT: this host only. Builtin transports off (they would add UDP on every interface
      and multicast 239.255.0.1 on the real interfaces); UDP bound to 127.0.0.1 plus SHM.
      Discovery (SPDP/EDP) is unicast to 127.0.0.1: no multicast locator at all, because the
      metatraffic unicast list is given and the multicast list is not (Fast DDS then adds no
      default multicast locator). Checked with `ss -uanp` while a test runs: every UDP socket
      of the process is bound to 127.0.0.1 (transport/dds/README.md).
    -->
    <participant profile_name="deckhand_local" is_default_profile="true">
      <rtps>
        <name>deckhand</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>deckhand_shm</transport_id>
          <transport_id>deckhand_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <!-- A crashed process is forgotten after 3 s (default 20 s); its writers'
                 liveliness (below) is lost much sooner. -->
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <readerHistoryMemoryPolicy>PREALLOCATED_WITH_REALLOC</readerHistoryMemoryPolicy>
          <writerHistoryMemoryPolicy>PREALLOCATED_WITH_REALLOC</writerHistoryMemoryPolicy>
        </builtin>
        <allocation>
          <!-- Preallocated proxies for the usual set-up; may still grow (maximum unset). -->
          <total_participants><initial>8</initial></total_participants>
          <total_readers><initial>16</initial></total_readers>
          <total_writers><initial>16</initial></total_writers>
        </allocation>
      </rtps>
    </participant>

    <!--
      The recorder's participant (deckhand record, launch --record): deckhand_local with a
      4 MiB UDP receive buffer. Every participant announces an SHM and a UDP unicast locator
      for user data, and Fast DDS 2.9 sends each sample to a same-host reader over BOTH
      (each transport selects its own locators; nothing drops the UDP one): the recorder's
      best-effort reader gets every sample twice, from its SHM receive thread and its UDP
      receive thread, keeps the first copy and discards any sample older than one already
      delivered. A sample is lost when one path drops it while the other is behind: the UDP
      socket buffer (208 KiB default: 166 samples, 8 ms at 20 000 msg/s) overflows while the
      SHM thread lags, and the UDP thread then delivers a newer sample first (bench/
      record_bench measured every gap at a depth of 166..167 samples in flight). With 4 MiB
      (the kernel doubles it: about 6500 VehicleState datagrams, 0.3 s at 20 000 msg/s) the
      UDP path holds what a descheduled recorder has not yet taken, and the SHM path (the
      writer's 512 buffers) no longer decides. recorder/README.md, "Where samples were lost".
    -->
    <participant profile_name="deckhand_recorder_local">
      <rtps>
        <name>deckhand</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>deckhand_shm</transport_id>
          <transport_id>deckhand_udp_loopback_recorder</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <readerHistoryMemoryPolicy>PREALLOCATED_WITH_REALLOC</readerHistoryMemoryPolicy>
          <writerHistoryMemoryPolicy>PREALLOCATED_WITH_REALLOC</writerHistoryMemoryPolicy>
        </builtin>
        <allocation>
          <total_participants><initial>8</initial></total_participants>
          <total_readers><initial>16</initial></total_readers>
          <total_writers><initial>16</initial></total_writers>
        </allocation>
      </rtps>
    </participant>

    <!--
      deckhand_local with DDS Security (docs/security.md): every participant authenticates
      with an X.509 identity (PKI-DH: ECDSA signatures, ECDH key agreement), may join the
      domain and use a topic only as its signed permissions allow (Access-Permissions, rules
      in the signed governance), and its traffic is encrypted (AES-GCM). Only the plugins are
      named here: deckhand::dds::Participant adds the certificate, key, governance and
      permissions files from $DECKHAND_DDS_SECURITY_DIR for identity $DECKHAND_DDS_IDENTITY
      (default: the process name), see transport/dds/include/deckhand/dds/security.hpp;
      scripts/make-test-pki.sh makes such a directory. Secured topics never use data sharing
      (Fast DDS turns it off); samples cross SHM / UDP as encrypted RTPS messages.
    -->
    <participant profile_name="deckhand_secure">
      <rtps>
        <name>deckhand</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>deckhand_shm</transport_id>
          <transport_id>deckhand_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <readerHistoryMemoryPolicy>PREALLOCATED_WITH_REALLOC</readerHistoryMemoryPolicy>
          <writerHistoryMemoryPolicy>PREALLOCATED_WITH_REALLOC</writerHistoryMemoryPolicy>
        </builtin>
        <allocation>
          <total_participants><initial>8</initial></total_participants>
          <total_readers><initial>16</initial></total_readers>
          <total_writers><initial>16</initial></total_writers>
        </allocation>
        <propertiesPolicy>
          <properties>
            <property>
              <name>dds.sec.auth.plugin</name>
              <value>builtin.PKI-DH</value>
            </property>
            <property>
              <name>dds.sec.access.plugin</name>
              <value>builtin.Access-Permissions</value>
            </property>
            <property>
              <name>dds.sec.crypto.plugin</name>
              <value>builtin.AES-GCM-GMAC</value>
            </property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>

    <!--
      Several hosts: discovery through a Fast DDS Discovery Server
        fastdds discovery -i 0 -l <server ip> -p 11811
      The server address below is a placeholder; deckhand::dds::Participant replaces the list
      with $DECKHAND_DISCOVERY_SERVER ("ip:port", several separated by ';', server ids 0, 1,
      ... in that order, as ROS_DISCOVERY_SERVER). UDP only: no SHM between hosts. Set
      DECKHAND_DDS_INTERFACES=ip[,ip] to bind UDP to chosen interfaces (tests: 127.0.0.1);
      127.0.0.1 is always added (a server on the client's own host is reached through loopback).
    -->
    <participant profile_name="deckhand_discovery_client">
      <rtps>
        <name>deckhand</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>deckhand_udp_network</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <!-- 44.53.00.5f.45.50.52.4f.53.49.4d.41 is the prefix of server id 0. -->
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- Reconnect to a restarted server within half a second. -->
            <clientAnnouncementPeriod><nanosec>500000000</nanosec></clientAnnouncementPeriod>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <!-- Unicast on every (allowed) interface and no metatraffic multicast: a client
               talks to its servers only. Without this list Fast DDS would also open the
               SPDP multicast group 239.255.0.1. -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>0.0.0.0</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!--
      Frame topics, sim_core <-> tire_service <-> rsd_controller: VehicleState, TireForces,
      RsdState (and RsdCommand, see its own profile).
      BEST_EFFORT + VOLATILE + KEEP_LAST 1: see the header. Deadline 5 ms = 5 frames at 1 kHz:
      the reader's REQUESTED_DEADLINE_MISSED count rises when a vehicle's samples stop (also
      when the simulation is paused; then it means nothing). Liveliness AUTOMATIC with a
      300 ms lease: the other side learns that the process is gone (tire service lost,
      sim_core lost) 300 ms after it dies, far sooner than the 3 s participant lease.
      Resource limits: 64 vehicles per domain, one sample each (bench/tire_service_capacity sweeps to 32).
    -->
    <data_writer profile_name="deckhand_frame_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>64</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>5000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
          <announcement_period><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="deckhand_frame_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>64</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>5000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!--
      RsdCommand, rsd_controller (or a station, or a user's tool) -> sim_core. As the frame
      topics, but a controller may run slower than the core: deadline 20 ms (a controller
      silent for 20 ms counts a miss). Liveliness AUTOMATIC, 300 ms lease: when the
      controller process dies the core sees alive_writers drop to 0 within 300 ms and brings
      the carriage to a safe stop (Health DEGRADED_CONTROLLER_LOST). AUTOMATIC liveliness
      is asserted by the participant, not by the control loop: a hung loop in a live process
      shows up as deadline misses, not as lost liveliness.

      EXCLUSIVE ownership (one controller at a time, docs/dds_contract.md "Who commands"):
      every reader of the topic (sim_core, the recorder, the station, interop readers) takes,
      per vehicle, only the samples of the strongest writer it holds alive. Strength 10 is
      the base of every controller (rsd_controller, a user's tool); the station raises its
      writer to 100 while a browser holds control (DataWriter::set_qos, mutable in Fast DDS
      2.9) and drops it to 0 and unregisters the vehicle when it lets go. Ownership passes to
      the next writer when the owner unregisters, lowers its strength, is deleted, or misses
      the reader's deadline (20 ms at sim_core and the recorder: a silent owner, e.g. a killed
      station, is skipped until it writes again; the liveliness lease does not do it while
      another AUTOMATIC writer lives, see deckhand_recorder_command_reader). Fast DDS 2.9: an EXCLUSIVE
      writer does not match a SHARED reader nor the other way round, so every Deckhand
      profile used on RsdCommand has an EXCLUSIVE variant below (lockstep, recorder, replay);
      deckhand::dds picks it for this topic (topic_traits.hpp, endpoint_profile).
      The reader keeps KEEP_LAST 8, not 1: Fast DDS 2.9.1 stores a received sample in the
      history (KEEP_LAST: replacing the instance's oldest when full) before it checks
      ownership (DataReaderImpl::on_new_cache_change_added), so with depth 1 every sample of
      a weaker writer evicted the owner's unread newest command and was then dropped itself:
      a reader that had not taken yet lost the owner's command (seen in
      TwoControllers.CoreReaderTakesOnlyTheStrongerWriter...). With depth 8 a rejected sample
      evicts nothing unless 8 of the owner's samples are unread, and then only the oldest.
    -->
    <data_writer profile_name="deckhand_command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>20000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
          <announcement_period><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="deckhand_command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>128</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>128</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>20000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!--
      Lockstep mode (sim_core waits for the answer to step k before step k + 1): the frame
      topics, but RELIABLE so that no answer is ever lost (a lost one would stall the run).
      Both sides of a topic must choose the lockstep pair (a RELIABLE reader does not match a
      BEST_EFFORT writer). KEEP_LAST 2: step k + 1 may be written while k is unacknowledged.
      No deadline: lockstep runs as fast or as slow as the slowest process.
    -->
    <data_writer profile_name="deckhand_lockstep_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>2</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
          <announcement_period><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeat every 10 ms so a lost sample is repaired within ~10 ms. -->
      <times><heartbeatPeriod><nanosec>10000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <!-- RsdCommand in lockstep: deckhand_lockstep_writer, EXCLUSIVE, base strength 10, and it
         offers the 20 ms deadline the recorder's command reader requests (a lockstep step
         slower than that only counts offered-deadline misses; sim_core's lockstep reader
         requests none). -->
    <data_writer profile_name="deckhand_lockstep_command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>2</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>20000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
          <announcement_period><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeat every 10 ms so a lost sample is repaired within ~10 ms. -->
      <times><heartbeatPeriod><nanosec>10000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="deckhand_lockstep_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>2</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>
    <!-- RsdCommand in lockstep: deckhand_lockstep_reader, EXCLUSIVE (see deckhand_command_writer). -->
    <data_reader profile_name="deckhand_lockstep_command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>2</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!--
      SimControl, stations / tools -> sim_core: commands are events, not state: none may be
      lost (RELIABLE) and none may be merged (KEEP_ALL, up to 16 queued per vehicle; Fast DDS
      requires max_samples >= max_instances * max_samples_per_instance).
      VOLATILE, not TRANSIENT_LOCAL: a core that starts late must not replay a station's old
      START / RESET / INJECT_FAULT; a sender waits until the core's reader is matched
      (Writer::wait_for_readers) before its first command. sequence_number in the sample
      lets the core drop duplicates. write() may block up to 100 ms when 16 commands of a
      vehicle are unacknowledged: SimControl is never written from a frame thread.
    -->
    <data_writer profile_name="deckhand_control_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="deckhand_control_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>16</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!--
      Streams without a frame deadline: ShipMotion (an external source, any rate), SimClock
      (replay time) and Health (about once a second per process). BEST_EFFORT, KEEP_LAST 1:
      only the newest value matters. Liveliness lease 1 s: a ship-motion source that dies
      is noticed within a second. 32 instances: Health is keyed by process name.
    -->
    <data_writer profile_name="deckhand_stream_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>32</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
          <announcement_period><nanosec>300000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="deckhand_stream_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>32</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!--
      Recorder (issue #11): one raw reader per topic. BEST_EFFORT matches both best-effort and
      reliable writers and never slows a writer with ACKs; infinite deadline and lease accept
      every writer. KEEP_ALL, 16384 samples per instance (0.8 s of one writer at 20 000 msg/s;
      Fast DDS wants max_samples >= max_instances * max_samples_per_instance):
      the take thread (recorder/record dds_capture.hpp) drains in batches every millisecond, and
      a descheduled take thread on a loaded machine leaves the samples here. A full history is
      a SAMPLE_REJECTED the recorder reports (with KEEP_LAST, an overwrite is no loss to DDS:
      depth 64 lost samples on a loaded 2-core machine without any SAMPLE_LOST; the recorder
      also counts sequence gaps itself). Payload size is not known before discovery (raw
      types), so histories may reallocate; memory grows only as far as it is used.
    -->
    <data_reader profile_name="deckhand_recorder_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1048576</max_samples>
          <max_instances>64</max_instances>
          <max_samples_per_instance>16384</max_samples_per_instance>
          <allocated_samples>256</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!--
      RsdCommand at the recorder: deckhand_recorder_reader, EXCLUSIVE, with sim_core's 20 ms
      deadline and 300 ms lease: it records the owner's stream as sim_core's reader elects it,
      i.e. what sim_core obeys (docs/dds_contract.md). The deadline is needed: Fast DDS 2.9.1's
      LivelinessManager asserts every AUTOMATIC writer it tracks whenever one of them is
      asserted (LivelinessManager::assert_liveliness), so while rsd_controller writes, a killed
      station never loses liveliness at a reader and is dropped only at the 3 s participant
      lease; a silent owner past the deadline is skipped at once. Every command writer offers
      20 ms (deckhand_lockstep_command_writer too, for this reader).
    -->
    <data_reader profile_name="deckhand_recorder_command_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1048576</max_samples>
          <max_instances>64</max_instances>
          <max_samples_per_instance>16384</max_samples_per_instance>
          <allocated_samples>256</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>20000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!--
      Replay: republishes recorded bytes. Offers what every best-effort Deckhand reader
      requests (deadline 5 ms, liveliness lease 300 ms); a replay slower than real time
      counts deadline misses at the readers. Does not match the RELIABLE SimControl and
      lockstep readers: commands are not replayed into a live core.
    -->
    <data_writer profile_name="deckhand_replay_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>64</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>5000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
          <announcement_period><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- RsdCommand replayed: deckhand_replay_writer, EXCLUSIVE, base strength 10. -->
    <data_writer profile_name="deckhand_replay_command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>64</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><nanosec>5000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><nanosec>300000000</nanosec></lease_duration>
          <announcement_period><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

  </profiles>
</dds>
