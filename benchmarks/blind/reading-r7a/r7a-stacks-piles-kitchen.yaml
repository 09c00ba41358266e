name: r7a-stacks-piles-kitchen
batch: "reading-r7a"
style: "stacks-piles"
description: >
  By the sink there's a stack of five plates. From the bottom up: two white ones, then a blue one, a green one, and a chipped white one on top.
  Next to it is a smaller pile of three bowls, all cream, with a wooden spoon resting in the top one.
  Over on the right a cookbook lies flat with my reading glasses folded on it.
requests:
  - text: the blue plate
    targets: [plate-3]
  - text: can you get me a white plate
    targets: [plate-1, plate-2, plate-5]
  - text: the plate on top
    targets: [plate-5]
  - text: the wooden spoon
    targets: [spoon-1]
  - text: the bottom bowl
    targets: [bowl-1]
  - text: hand me the cookbook
    targets: [book-1]
objects:
  - id: plate-1
    category: plate
    color: white
    position: [-0.35, 0.40, 0.01]
  - id: plate-2
    category: plate
    color: white
    position: [-0.35, 0.40, 0.03]
    rests_on: plate-1
  - id: plate-3
    category: plate
    color: blue
    position: [-0.35, 0.40, 0.05]
    rests_on: plate-2
  - id: plate-4
    category: plate
    color: green
    position: [-0.35, 0.40, 0.07]
    rests_on: plate-3
  - id: plate-5
    category: plate
    color: white
    state: chipped
    position: [-0.35, 0.40, 0.09]
    rests_on: plate-4
  - id: bowl-1
    category: bowl
    color: cream
    position: [-0.05, 0.40, 0.03]
  - id: bowl-2
    category: bowl
    color: cream
    position: [-0.05, 0.40, 0.05]
    rests_on: bowl-1
  - id: bowl-3
    category: bowl
    color: cream
    position: [-0.05, 0.40, 0.07]
    rests_on: bowl-2
  - id: spoon-1
    category: wooden spoon
    material: wooden
    position: [-0.05, 0.40, 0.09]
    in: bowl-3
  - id: book-1
    category: cookbook
    position: [0.40, 0.35, 0.015]
  - id: glasses-1
    category: glasses
    kind: reading
    state: folded
    position: [0.40, 0.35, 0.04]
    rests_on: book-1
