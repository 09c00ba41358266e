name: r1-ops-bottle-line
batch: reading-r1
style: operator-notes
description: "Five bottles, single line parallel to front edge, y ~35 cm, x from -20 to +20 cm at 10 cm pitch; numbered 1-5 from the left. #1 and #3 full, #2 empty, #4 and #5 half full. Caps all blue except #4 (red cap). Funnel 15 cm directly behind #3."
requests:
  - text: "an empty bottle"
    targets: ["bottle-2"]
  - text: "the bottle with the red cap"
    targets: ["bottle-4"]
  - text: "a full bottle"
    targets: ["bottle-1", "bottle-3"]
  - text: "the funnel"
    targets: ["funnel-1"]
objects:
  - {id: "bottle-1", category: "bottle", position: [-0.2, 0.35, 0.1], state: "full", cap_color: "blue"}
  - {id: "bottle-2", category: "bottle", position: [-0.1, 0.35, 0.1], state: "empty", cap_color: "blue"}
  - {id: "bottle-3", category: "bottle", position: [0.0, 0.35, 0.1], state: "full", cap_color: "blue"}
  - {id: "bottle-4", category: "bottle", position: [0.1, 0.35, 0.1], state: "half full", cap_color: "red"}
  - {id: "bottle-5", category: "bottle", position: [0.2, 0.35, 0.1], state: "half full", cap_color: "blue"}
  - {id: "funnel-1", category: "funnel", position: [0.0, 0.5, 0.05]}
