name: r14b-terse-list-breakfast
batch: "reading-r14b"
style: "terse-list"
description: >-
  Plate with two slices of toast. Butter dish. Jar of strawberry jam, a knife,
  teapot, blue mug, white mug, milk jug, bowl with three boiled eggs.
requests:
  - text: a mug please
    targets: [mug-1, mug-2]
  - text: pass the jam
    targets: [jar-1]
  - text: the white mug
    targets: [mug-2]
  - text: one of the eggs
    targets: [egg-1, egg-2, egg-3]
  - text: can I get a slice of toast
    targets: [toast-1, toast-2]
  - text: the milk
    targets: [jug-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.20, 0.25, 0.01]
  - id: toast-1
    category: toast
    position: [-0.23, 0.25, 0.025]
    rests_on: plate-1
  - id: toast-2
    category: toast
    position: [-0.17, 0.26, 0.025]
    rests_on: plate-1
  - id: butter-dish-1
    category: butter dish
    position: [-0.05, 0.35, 0.03]
  - id: jar-1
    category: jar
    position: [0.05, 0.40, 0.05]
    contents: strawberry jam
  - id: knife-1
    category: knife
    position: [-0.02, 0.20, 0.005]
  - id: teapot-1
    category: teapot
    position: [0.30, 0.55, 0.09]
  - id: mug-1
    category: mug
    position: [0.20, 0.25, 0.05]
    color: blue
  - id: mug-2
    category: mug
    position: [0.35, 0.25, 0.05]
    color: white
  - id: jug-1
    category: jug
    position: [0.15, 0.50, 0.07]
    contents: milk
  - id: bowl-1
    category: bowl
    position: [-0.35, 0.50, 0.04]
  - id: egg-1
    category: egg
    position: [-0.37, 0.50, 0.04]
    in: bowl-1
    state: boiled
  - id: egg-2
    category: egg
    position: [-0.33, 0.51, 0.04]
    in: bowl-1
    state: boiled
  - id: egg-3
    category: egg
    position: [-0.35, 0.48, 0.06]
    in: bowl-1
    state: boiled
