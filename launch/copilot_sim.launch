<!-- Simulator + map server + copilot on a map and world (default: the demo building).
     roslaunch osmag_copilot copilot_sim.launch [speedup:=max] [llm:=...] [rviz:=true] -->
<launch>
  <arg name="map" default="$(find osmag_copilot)/maps/demo_building.osm"/>
  <arg name="world" default="$(find osmag_copilot)/config/demo_world.yaml"/>
  <arg name="speedup" default="1.0"/>
  <arg name="llm" default="offline"/>
  <arg name="experience_file" default="$(env HOME)/.ros/osmag_copilot/experience.json"/>
  <arg name="events_file" default="$(env HOME)/.ros/osmag_copilot/events.json"/>
  <!-- clear_events:=true: events_file is set aside at start (FILE.cleared-TIME), not restored -->
  <arg name="clear_events" default="false"/>
  <arg name="clock_anchor" default=""/>
  <arg name="copilot_respawn" default="false"/>
  <arg name="stage_sim_required" default="true"/>
  <arg name="stage_sim_respawn" default="false"/>
  <arg name="strict" default="true"/>
  <arg name="rviz" default="false"/>
  <!-- record:=true writes the mission's topics to a bag (python3-rosbag); the bag-plot
       command of the CLI draws it (README) -->
  <arg name="record" default="false"/>
  <arg name="bag" default="$(env HOME)/.ros/osmag_copilot/mission.bag"/>
  <include file="$(find osmag_copilot)/launch/sim.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="stage_sim_required" value="$(arg stage_sim_required)"/>
    <arg name="stage_sim_respawn" value="$(arg stage_sim_respawn)"/>
    <arg name="strict" value="$(arg strict)"/>
  </include>
  <node pkg="osmag_copilot" type="copilot_node" name="copilot" output="screen"
        respawn="$(arg copilot_respawn)">
    <rosparam command="load" file="$(find osmag_copilot)/config/copilot.yaml"/>
    <param name="map" value="$(arg map)"/>
    <param name="llm" value="$(arg llm)"/>
    <param name="experience_file" value="$(arg experience_file)"/>
    <param name="events_file" value="$(arg events_file)"/>
    <param name="clear_events" value="$(arg clear_events)"/>
    <param name="clock_anchor" value="$(arg clock_anchor)"/>
  </node>
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
        args="-O $(arg bag) /base_pose_ground_truth /level /copilot/planned_path
              /copilot/markers /notifications /copilot/navigate/goal
              /copilot/navigate/feedback /copilot/navigate/result /diagnostics
              /copilot/instruction"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find osmag_copilot)/config/copilot.rviz"/>
</launch>
