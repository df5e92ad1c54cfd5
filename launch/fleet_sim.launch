<!-- A fleet in one simulated building: stage_sim with the robots of the world file, per
     robot NAME a map server and a copilot at /NAME/copilot, and the fleet node /fleet that
     judges /notifications once and shares events, experience and door states.
     roslaunch osmag_copilot fleet_sim.launch [world:=...] [speedup:=max] [llm:=...]
     docs/FLEET.md -->
<launch>
  <arg name="map" default="$(find osmag_copilot)/maps/demo_building.osm"/>
  <arg name="world" default="$(find osmag_copilot)/config/fleet_world.yaml"/>
  <arg name="speedup" default="1.0"/>
  <arg name="llm" default="offline"/>
  <arg name="state_dir" default="$(env HOME)/.ros/osmag_copilot/fleet"/>
  <arg name="failure_validity_s" default="600"/>
  <arg name="clock_anchor" default=""/>
  <arg name="fleet_respawn" default="false"/>
  <!-- clear_events:=true: the fleet's events and judged notices, and every robot's local
       events, are set aside at start (renamed FILE.cleared-TIME), not restored -->
  <arg name="clear_events" default="false"/>
  <arg name="copilot_respawn" default="false"/>
  <arg name="strict" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="osmag_copilot" type="fleet_node" name="fleet" output="screen"
        respawn="$(arg fleet_respawn)" respawn_delay="1">
    <param name="map" value="$(arg map)"/>
    <param name="llm" value="$(arg llm)"/>
    <param name="experience_file" value="$(arg state_dir)/fleet_experience.json"/>
    <param name="events_file" value="$(arg state_dir)/fleet_events.json"/>
    <param name="notices_file" value="$(arg state_dir)/fleet_notices.json"/>
    <param name="clear_events" value="$(arg clear_events)"/>
    <param name="clock_anchor" value="$(arg clock_anchor)"/>
  </node>
  <node pkg="osmag_copilot" type="fleet_robots" name="fleet_robots" output="screen"
        required="true">
    <param name="map" value="$(arg map)"/>
    <param name="world" value="$(arg world)"/>
    <param name="speedup" value="$(arg speedup)"/>
    <param name="llm" value="$(arg llm)"/>
    <param name="strict" value="$(arg strict)"/>
    <param name="state_dir" value="$(arg state_dir)"/>
    <param name="failure_validity_s" value="$(arg failure_validity_s)"/>
    <param name="clear_events" value="$(arg clear_events)"/>
    <param name="clock_anchor" value="$(arg clock_anchor)"/>
    <param name="copilot_respawn" value="$(arg copilot_respawn)"/>
    <param name="copilot_yaml" value="$(find osmag_copilot)/config/copilot.yaml"/>
    <param name="move_base_yaml" value="$(find osmag_copilot)/config/move_base.yaml"/>
  </node>
</launch>
