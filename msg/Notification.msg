# A campus notification (e-mail, notice board, time or weather update) for the
# NavigationEventMonitor. Text from outside: it may only restrict where the robot goes.
Header header
string source       # who sent it (mail list, building office, clock, weather service)
string subject
string body
string send_time    # as written by the sender, e.g. "2024-07-06 10:00"; empty if unknown
