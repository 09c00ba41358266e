name: r9a-non-native-kitchen
batch: "reading-r9a"
style: "non-native"
description: >
  In kitchen table I have put the things for make a cake. Flour bag is open, at the back. Eggs, six,
  they are in the box. Butter on small plate, is soft already. Sugar is in the glass jar with the
  wood lid. Then the mixing bowl big, and inside the bowl is the whisk. Scale for weigh is on the right
  side of all this.
requests:
  - text: the whisk
    targets: [whisk-1]
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6]
  - text: the sugar
    targets: [jar-1]
  - text: the butter
    targets: [butter-1]
  - text: the flour
    targets: [bag-1]
  - text: the scale
    targets: [scale-1]
objects:
  - id: bag-1
    category: bag
    position: [-0.10, 0.55, 0.10]
    contents: flour
    state: open
  - id: box-1
    category: egg box
    position: [-0.30, 0.30, 0.03]
  - id: egg-1
    category: egg
    position: [-0.35, 0.28, 0.04]
    in: box-1
  - id: egg-2
    category: egg
    position: [-0.30, 0.28, 0.04]
    in: box-1
  - id: egg-3
    category: egg
    position: [-0.25, 0.28, 0.04]
    in: box-1
  - id: egg-4
    category: egg
    position: [-0.35, 0.32, 0.04]
    in: box-1
  - id: egg-5
    category: egg
    position: [-0.30, 0.32, 0.04]
    in: box-1
  - id: egg-6
    category: egg
    position: [-0.25, 0.32, 0.04]
    in: box-1
  - id: plate-1
    category: plate
    position: [-0.05, 0.15, 0.01]
    size: small
  - id: butter-1
    category: butter
    position: [-0.05, 0.15, 0.03]
    rests_on: plate-1
    state: soft
  - id: jar-1
    category: jar
    position: [0.10, 0.40, 0.08]
    material: glass
    contents: sugar
  - id: lid-1
    category: lid
    position: [0.10, 0.40, 0.16]
    rests_on: jar-1
    material: wood
  - id: bowl-1
    category: mixing bowl
    position: [0.15, 0.20, 0.07]
    size: big
  - id: whisk-1
    category: whisk
    position: [0.15, 0.20, 0.08]
    in: bowl-1
  - id: scale-1
    category: scale
    position: [0.45, 0.25, 0.02]
