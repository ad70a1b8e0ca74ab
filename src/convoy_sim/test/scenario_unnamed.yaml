# A scenario without a name: it is named after the file (scenario_unnamed).
leader: {start: {x: 1.5, y: 0.0, yaw: 0.0}}
followers: [{}]
