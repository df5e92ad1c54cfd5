# The demo building with two robots side by side: the copilot's and the baseline.
closed_passages:
  - SBa-F2-08_to_SBa-F2-COR
robots:
  - name: copilot
    start: {area: SB-F1-LOBBY, x: 36.0, yaw: 1.5708}
  - name: baseline
    start: {area: SB-F1-LOBBY, x: 39.0, yaw: 1.5708}
