<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS QoS of the teleoperation system's topics: one writer and one reader profile per QoS
  class, the same in every deployment (topics.hpp names the profile of each topic). Loaded by
  every participant next to its deployment's participant profiles file (TransportConfig::qos_file,
  deployment key transport.qos_file; default: qos.xml in the folder of profiles_file).
    teleop_stream_*   joint states and Cartesian commands: freshness over completeness.
    teleop_command_*  operator commands: every command arrives (keep all), late joiners get recent ones.
    teleop_status_*   station status, keyed by station name: the last report of each station.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Streams at the 10 ms control period (seed ch. 6). A late or lost sample is replaced by
         the next one, and a CartesianCommand carries the absolute target pose, so retransmission
         would only deliver stale data: best effort, volatile. Writers and readers keep the last 4, as
         many as the stations' stream FIFOs (topics.hpp): samples that arrive together must not be
         overwritten before the reader's listener takes them (with data-sharing on one host the
         reader takes them from the writer's history, so the writer's depth counts too).
         No deadline QoS: Fast DDS restarts a deadline timer on every sample, which wakes its
         event thread; at 1 kHz that cost 30-40 % of each station's CPU (docs/benchmarks_latency.md).
         The stations detect a quiet stream themselves (StreamGuard, command and master timeouts). -->
    <data_writer profile_name="teleop_stream_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_writer>

    <data_reader profile_name="teleop_stream_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>4</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- Operator commands are rare events that must not be lost: reliable. Transient local, so a
         station that starts (or restarts) late still learns an e-stop or scale already issued.
         The writer keeps every command until all its readers acknowledged it (keep all): a burst
         written right after an e-stop can never push the e-stop out of the writer's history
         before a slow reader has it (with keep last 64, a 1000-command storm did, on a loaded
         host). ASSUMPTION: room for 256 unacknowledged commands; a write beyond that waits up to
         100 ms for acknowledgements and then fails (and the console says so) instead of
         discarding an older command. A late joiner receives up to the 256 most recent commands
         in order and must judge old ones by publish_time_ns. Every station latches an e-stop on
         arrival (EstopLatch), so the reader's depth does not matter for it. -->
    <data_writer profile_name="teleop_command_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>0</sec>
            <nanosec>100000000</nanosec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_writer>

    <data_reader profile_name="teleop_command_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_reader>

    <!-- Status is keyed by station name: keep last 1 per station, reliable and transient local,
         so a console or recorder that joins late sees the latest report of every station. -->
    <data_writer profile_name="teleop_status_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_writer>

    <data_reader profile_name="teleop_status_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
