<!-- Two robots in one stage_sim, namespaced copilot/ and baseline/, each with its own map
     server (the copilot's gets restricted; the baseline keeps the full map). -->
<launch>
  <arg name="map" default="$(find osmag_copilot)/maps/demo_building.osm"/>
  <arg name="world" default="$(find osmag_copilot)/config/two_robots_world.yaml"/>
  <arg name="speedup" default="1.0"/>
  <arg name="resolution" default="0.05"/>
  <arg name="strict" default="false"/>
  <param name="/use_sim_time" value="true"/>
  <group ns="copilot">
    <node pkg="osmag_copilot" type="osmag_map_server" name="osmag_map_server" output="screen">
      <param name="map" value="$(arg map)"/>
      <param name="resolution" value="$(arg resolution)"/>
    </node>
    <rosparam ns="move_base" command="load" file="$(find osmag_copilot)/config/move_base.yaml"/>
  </group>
  <group ns="baseline">
    <node pkg="osmag_copilot" type="osmag_map_server" name="osmag_map_server" output="screen">
      <param name="map" value="$(arg map)"/>
      <param name="resolution" value="$(arg resolution)"/>
    </node>
    <rosparam ns="move_base" command="load" file="$(find osmag_copilot)/config/move_base.yaml"/>
  </group>
  <node pkg="osmag_copilot" type="stage_sim" name="stage_sim" output="screen" required="true">
    <param name="map" value="$(arg map)"/>
    <param name="world" value="$(arg world)"/>
    <param name="speedup" value="$(arg speedup)"/>
    <param name="strict" value="$(arg strict)"/>
  </node>
</launch>
