# What the fleet node shares with every robot (latched, republished every
# ~publish_period seconds as the fleet's heartbeat).
Header header
NavigationEvent[] events
TraversalRecord[] records     # every robot's traversals (the newest ~max_records)
string[] closed_doors         # passage way ids the building's door feed reports closed
uint32 notifications          # notifications judged so far
