# An event the NavigationEventMonitor tracks (times in the monitor's calendar, ISO 8601).
string name
string summary
string start
string end
string[] areas          # leaf area ids to avoid
string[] soft_areas     # leaf area ids to try to avoid
string source           # the notifications it came from
string reason
uint32 count            # notices merged into it
string[] flags
