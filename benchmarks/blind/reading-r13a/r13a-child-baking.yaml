name: r13a-child-baking
batch: "reading-r13a"
style: "child"
description: >
  Me and mum are making cookies!! There is a big bowl with flour in it and the
  wooden spoon is in the bowl too. There are two eggs and one is cracked already
  oops. The sugar is in a jar. The butter is on a little plate. And there are
  cookie cutters a star one and a heart one and the heart one is my favourite.
  The rolling pin is next to them.
requests:
  - text: "the cracked egg"
    targets: [egg-2]
  - text: "an egg please"
    targets: [egg-1, egg-2]
  - text: "the heart cutter"
    targets: [cutter-2]
  - text: "pass the butter"
    targets: [butter-1]
  - text: "the sugar"
    targets: [jar-1]
  - text: "a cookie cutter"
    targets: [cutter-1, cutter-2]
objects:
  - id: bowl-1
    category: bowl
    position: [0.00, 0.40, 0.07]
    contents: flour
    size: big
  - id: spoon-1
    category: spoon
    position: [0.03, 0.40, 0.10]
    in: bowl-1
    material: wooden
  - id: egg-1
    category: egg
    position: [-0.25, 0.25, 0.03]
  - id: egg-2
    category: egg
    position: [-0.20, 0.24, 0.03]
    state: cracked
  - id: jar-1
    category: jar
    position: [-0.35, 0.55, 0.07]
    contents: sugar
  - id: plate-1
    category: plate
    position: [0.30, 0.50, 0.01]
    size: little
  - id: butter-1
    category: butter
    position: [0.30, 0.50, 0.03]
    rests_on: plate-1
  - id: cutter-1
    category: cookie cutter
    position: [0.20, 0.20, 0.01]
    shape: star
  - id: cutter-2
    category: cookie cutter
    position: [0.27, 0.20, 0.01]
    shape: heart
  - id: rolling-pin-1
    category: rolling pin
    position: [0.35, 0.25, 0.03]
