# Two robots side by side in one world (the paper's robot and the baseline).
closed_passages: [SBa-F2-08_to_SBa-F2-COR]
robots:
  - name: copilot
    start: {x: 4.0, y: 11.0, yaw: 0.0, level: "2"}
  - name: baseline
    start: {x: 4.0, y: 12.0, yaw: 0.0, level: "2"}
