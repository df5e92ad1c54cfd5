<!-- The paper's side-by-side set-up: one simulator, the copilot's robot (copilot/) and the
     plain move_base baseline (baseline/, full map, never restricted). -->
<launch>
  <arg name="map" default="$(find osmag_copilot)/maps/demo_building.osm"/>
  <arg name="world" default="$(find osmag_copilot)/config/two_robots_world.yaml"/>
  <arg name="speedup" default="1.0"/>
  <arg name="llm" default="offline"/>
  <arg name="experience_file" default="$(env HOME)/.ros/osmag_copilot/experience.json"/>
  <arg name="events_file" default="$(env HOME)/.ros/osmag_copilot/events.json"/>
  <include file="$(find osmag_copilot)/launch/sim_two_robots.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="strict" value="true"/>
  </include>
  <!-- /copilot drives the copilot/ robot; the baseline/ robot gets plain move_base goals -->
  <node pkg="osmag_copilot" type="copilot_node" name="copilot" output="screen">
    <rosparam command="load" file="$(find osmag_copilot)/config/copilot.yaml"/>
    <param name="map" value="$(arg map)"/>
    <param name="llm" value="$(arg llm)"/>
    <param name="experience_file" value="$(arg experience_file)"/>
    <param name="events_file" value="$(arg events_file)"/>
    <param name="move_base" value="/copilot/move_base"/>
    <param name="restrict_service" value="/copilot/restrict_map"/>
    <param name="reset_service" value="/copilot/reset_map"/>
    <param name="set_level_service" value="/copilot/set_level"/>
    <param name="ride_elevator" value="/copilot/ride_elevator"/>
    <param name="initialpose_topic" value="/copilot/initialpose"/>
    <param name="map_topic" value="/copilot/map"/>
    <param name="base_frame" value="copilot/base_link"/>
    <param name="robot_name" value="copilot"/>
    <remap from="level" to="/copilot/level"/>
    <remap from="odom" to="/copilot/odom"/>
  </node>
</launch>
