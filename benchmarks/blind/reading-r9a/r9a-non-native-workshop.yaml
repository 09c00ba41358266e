name: r9a-non-native-workshop
batch: "reading-r9a"
style: "non-native"
description: >
  Workbench of my garage. Drill is lying there, the battery is take out and is next of it. Many
  screws in a tin, I not count them. The saw hang over the edge on the left side, careful. Two rag,
  one is dirty with oil and one is clean, clean one is folded. Also a can of WD-40.
requests:
  - text: the drill battery
    targets: [battery-1]
  - text: the clean rag
    targets: [rag-2]
  - text: a rag
    targets: [rag-1, rag-2]
  - text: the tin of screws
    targets: [tin-1]
  - text: the saw
    targets: [saw-1]
  - text: the WD-40
    targets: [can-1]
objects:
  - id: drill-1
    category: drill
    position: [0.0, 0.35, 0.05]
  - id: battery-1
    category: battery
    position: [0.12, 0.35, 0.03]
  - id: tin-1
    category: tin
    position: [0.30, 0.45, 0.04]
    contents: screws
  - id: saw-1
    category: saw
    position: [-0.55, 0.25, 0.01]
  - id: rag-1
    category: rag
    position: [0.20, 0.15, 0.01]
    state: dirty
  - id: rag-2
    category: rag
    position: [0.35, 0.15, 0.02]
    state: clean
  - id: can-1
    category: can
    position: [-0.20, 0.40, 0.09]
    brand: wd-40
