# One robot's attempt at one passage: the fleet's shared experience.
string id               # ROBOT:SESSION:SERIAL, unique: a record sent twice counts once
string robot
string passage          # way id of the passage
bool success
string time             # ISO 8601, the robot's copilot calendar
string note
