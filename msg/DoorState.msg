# A door's state as the building reports it (modelled on Open-RMF's
# rmf_door_msgs/DoorState). Topic /door_states; the fleet node marks the passage closed
# for every robot while its mode is MODE_CLOSED.
uint8 MODE_CLOSED=0
uint8 MODE_MOVING=1
uint8 MODE_OPEN=2
time door_time          # when the state was observed (an older state is ignored)
string door_name        # a passage of the map: its name ("A_to_B") or way id
uint8 current_mode
