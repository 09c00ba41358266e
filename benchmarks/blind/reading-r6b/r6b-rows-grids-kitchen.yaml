name: r6b-rows-grids-kitchen
batch: "reading-r6b"
style: "rows-grids"
description: >
  Along the back of the worktop the spice jars stand in a line: paprika, cumin,
  cinnamon, oregano, and one with no label at the right-hand end. In front of
  them is a row of three egg cups, each with a boiled egg in it, and the middle
  egg is cracked. Closest to me there's a tea towel with four mugs upside down
  on it, left to right white, white, striped, striped; the second white one has
  a chip in the rim.
requests:
  - text: the cumin
    targets: [jar-2]
  - text: the third spice jar from the left
    targets: [jar-3]
  - text: the jar with no label
    targets: [jar-5]
  - text: the cracked egg
    targets: [egg-2]
  - text: an egg that isn't cracked
    targets: [egg-1, egg-3]
  - text: a striped mug
    targets: [mug-3, mug-4]
  - text: the chipped mug
    targets: [mug-2]
objects:
  - id: jar-1
    category: spice jar
    position: [-0.24, 0.60, 0.05]
    contents: paprika
  - id: jar-2
    category: spice jar
    position: [-0.12, 0.60, 0.05]
    contents: cumin
  - id: jar-3
    category: spice jar
    position: [0.00, 0.60, 0.05]
    contents: cinnamon
  - id: jar-4
    category: spice jar
    position: [0.12, 0.60, 0.05]
    contents: oregano
  - id: jar-5
    category: spice jar
    position: [0.24, 0.60, 0.05]
    state: no label
  - id: eggcup-1
    category: egg cup
    position: [-0.10, 0.40, 0.025]
  - id: egg-1
    category: egg
    position: [-0.10, 0.40, 0.06]
    in: eggcup-1
    kind: boiled
  - id: eggcup-2
    category: egg cup
    position: [0.00, 0.40, 0.025]
  - id: egg-2
    category: egg
    position: [0.00, 0.40, 0.06]
    in: eggcup-2
    kind: boiled
    state: cracked
  - id: eggcup-3
    category: egg cup
    position: [0.10, 0.40, 0.025]
  - id: egg-3
    category: egg
    position: [0.10, 0.40, 0.06]
    in: eggcup-3
    kind: boiled
  - id: towel-1
    category: tea towel
    position: [0.00, 0.15, 0.003]
  - id: mug-1
    category: mug
    position: [-0.18, 0.15, 0.055]
    rests_on: towel-1
    color: white
    orientation: upside down
  - id: mug-2
    category: mug
    position: [-0.06, 0.15, 0.055]
    rests_on: towel-1
    color: white
    orientation: upside down
    state: chipped
  - id: mug-3
    category: mug
    position: [0.06, 0.15, 0.055]
    rests_on: towel-1
    pattern: striped
    orientation: upside down
  - id: mug-4
    category: mug
    position: [0.18, 0.15, 0.055]
    rests_on: towel-1
    pattern: striped
    orientation: upside down
