<!-- The demo building in stage_sim with the osmAG map server and move_base.
     roslaunch osmag_copilot sim.launch [speedup:=max] [world:=...] [map:=...] -->
<launch>
  <arg name="map" default="$(find osmag_copilot)/maps/demo_building.osm"/>
  <arg name="world" default="$(find osmag_copilot)/config/demo_world.yaml"/>
  <arg name="speedup" default="1.0"/>
  <arg name="level" default=""/>
  <arg name="resolution" default="0.05"/>
  <!-- stage_sim takes the launch down when it dies, unless respawned (fault tests) -->
  <arg name="stage_sim_required" default="true"/>
  <arg name="stage_sim_respawn" default="false"/>
  <!-- strict: stage_sim's move_base takes goals in the global frame only, as move_base does
       (floors change through the ride_elevator action) -->
  <arg name="strict" default="false"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="osmag_copilot" type="osmag_map_server" name="osmag_map_server" output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="level" value="$(arg level)"/>
    <param name="resolution" value="$(arg resolution)"/>
  </node>
  <node pkg="osmag_copilot" type="stage_sim" name="stage_sim" output="screen"
        required="$(arg stage_sim_required)" respawn="$(arg stage_sim_respawn)">
    <param name="map" value="$(arg map)"/>
    <param name="world" value="$(arg world)"/>
    <param name="speedup" value="$(arg speedup)"/>
    <param name="strict" value="$(arg strict)"/>
  </node>
  <rosparam ns="move_base" command="load" file="$(find osmag_copilot)/config/move_base.yaml"/>
</launch>
