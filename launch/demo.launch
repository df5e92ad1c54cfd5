<!-- The README demo: everything, one mission, a summary and a PNG, then it exits. -->
<launch>
  <arg name="out" default="$(env PWD)/demo_out"/>
  <arg name="llm" default="offline"/>
  <arg name="record" default="false"/>
  <include file="$(find osmag_copilot)/launch/copilot_sim.launch">
    <arg name="speedup" value="max"/>
    <arg name="llm" value="$(arg llm)"/>
    <arg name="experience_file" value="$(arg out)/experience.json"/>
    <arg name="events_file" value="$(arg out)/events.json"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="bag" value="$(arg out)/mission.bag"/>
  </include>
  <node pkg="osmag_copilot" type="copilot_demo" name="copilot_demo" output="screen"
        required="true">
    <param name="map" value="$(find osmag_copilot)/maps/demo_building.osm"/>
    <param name="out" value="$(arg out)"/>
  </node>
</launch>
