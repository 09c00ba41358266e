name: r10b-non-native-bathroom
batch: "reading-r10b"
style: "non-native"
description: >
  On the little table in bathroom, near of the sink, there are: a hair dryer
  which is pink, the brush for the hair, and three bottles. The bottles is
  shampoo, conditioner and one of body wash, and the shampoo is the most big.
  Also cotton pads inside a glass jar and the scissor for nails. Towel is not
  there, I take it already to wash.
requests:
  - text: the biggest bottle
    targets: [bottle-1]
  - text: pass me a bottle
    targets: [bottle-1, bottle-2, bottle-3]
  - text: hand me the towel
    targets: []
  - text: the cotton pads
    targets: [jar-1]
  - text: nail scissors please
    targets: [scissors-1]
  - text: the pink thing
    targets: [dryer-1]
objects:
  - id: dryer-1
    category: hair dryer
    position: [-0.3, 0.3, 0.05]
    color: pink
  - id: brush-1
    category: hairbrush
    position: [-0.1, 0.15, 0.02]
  - id: bottle-1
    category: bottle
    position: [0.1, 0.5, 0.12]
    contents: shampoo
    size: 2
  - id: bottle-2
    category: bottle
    position: [0.2, 0.5, 0.09]
    contents: conditioner
    size: 1
  - id: bottle-3
    category: bottle
    position: [0.3, 0.5, 0.09]
    contents: body wash
    size: 1
  - id: jar-1
    category: jar
    position: [0.25, 0.2, 0.05]
    material: glass
    contents: cotton pads
  - id: scissors-1
    category: scissors
    position: [0.05, 0.15, 0.005]
    kind: nail
