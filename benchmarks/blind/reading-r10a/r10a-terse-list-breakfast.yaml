name: r10a-terse-list-breakfast
batch: "reading-r10a"
style: "terse-list"
description: >
  Kitchen table. Bowl with three lemons, a mug, two spoons, butter knife, jar of jam,
  toast rack with four slices in it, salt and pepper.
requests:
  - text: grab me a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the jam
    targets: [jar-1]
  - text: could I have a spoon
    targets: [spoon-1, spoon-2]
  - text: pass the pepper
    targets: [shaker-2]
  - text: a slice of toast
    targets: [toast-1, toast-2, toast-3, toast-4]
  - text: the sugar bowl please
    targets: []
objects:
  - id: bowl-1
    category: bowl
    position: [-0.3, 0.5, 0.04]
  - id: lemon-1
    category: lemon
    position: [-0.33, 0.5, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.27, 0.5, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.3, 0.54, 0.06]
    in: bowl-1
  - id: mug-1
    category: mug
    position: [0.35, 0.3, 0.05]
  - id: spoon-1
    category: spoon
    position: [0.2, 0.15, 0.005]
  - id: spoon-2
    category: spoon
    position: [0.25, 0.15, 0.005]
  - id: knife-1
    category: knife
    position: [-0.05, 0.15, 0.005]
    kind: butter
  - id: jar-1
    category: jar
    position: [0.0, 0.62, 0.05]
    contents: jam
  - id: rack-1
    category: toast rack
    position: [0.1, 0.45, 0.04]
  - id: toast-1
    category: toast
    position: [0.04, 0.45, 0.06]
    in: rack-1
  - id: toast-2
    category: toast
    position: [0.08, 0.45, 0.06]
    in: rack-1
  - id: toast-3
    category: toast
    position: [0.12, 0.45, 0.06]
    in: rack-1
  - id: toast-4
    category: toast
    position: [0.16, 0.45, 0.06]
    in: rack-1
  - id: shaker-1
    category: salt shaker
    position: [0.4, 0.62, 0.04]
  - id: shaker-2
    category: pepper shaker
    position: [0.46, 0.62, 0.04]
