name: r4a-typos-party
batch: "reading-r4a"
style: "typos"
description: >
  Dining table after the party, its a mess. Big glass bowl of punch in the
  midle, about half gone, with the ladel in it. Eigth plastic cups stacked in
  two stacks of four, the red ones on the left and the clear ones to the rigth
  of them. The birthday cake is on it's cake stand with one slcie missing, and
  the cake knife is lying in front of it next to a ligther. Also a card, still in
  its envelop, at the front.
requests:
  - text: "a red cup"
    targets: [cup-1, cup-2, cup-3, cup-4]
  - text: "any cup"
    targets: [cup-1, cup-2, cup-3, cup-4, cup-5, cup-6, cup-7, cup-8]
  - text: "the top clear cup"
    targets: [cup-8]
  - text: "the ladle"
    targets: [ladle-1]
  - text: "bring me the cake"
    targets: [cake-1]
  - text: "the card"
    targets: [card-1]
  - text: "the cake stand"
    targets: [stand-1]
objects:
  - id: bowl-1
    category: bowl
    position: [0.0, 0.5, 0.08]
    material: glass
    contents: punch
    state: half gone
  - id: ladle-1
    category: ladle
    position: [0.02, 0.5, 0.12]
    in: bowl-1
  - id: cup-1
    category: cup
    position: [-0.4, 0.35, 0.05]
    material: plastic
    color: red
  - id: cup-2
    category: cup
    position: [-0.4, 0.35, 0.062]
    rests_on: cup-1
    material: plastic
    color: red
  - id: cup-3
    category: cup
    position: [-0.4, 0.35, 0.074]
    rests_on: cup-2
    material: plastic
    color: red
  - id: cup-4
    category: cup
    position: [-0.4, 0.35, 0.086]
    rests_on: cup-3
    material: plastic
    color: red
  - id: cup-5
    category: cup
    position: [-0.28, 0.35, 0.05]
    material: plastic
    color: clear
  - id: cup-6
    category: cup
    position: [-0.28, 0.35, 0.062]
    rests_on: cup-5
    material: plastic
    color: clear
  - id: cup-7
    category: cup
    position: [-0.28, 0.35, 0.074]
    rests_on: cup-6
    material: plastic
    color: clear
  - id: cup-8
    category: cup
    position: [-0.28, 0.35, 0.086]
    rests_on: cup-7
    material: plastic
    color: clear
  - id: stand-1
    category: cake stand
    position: [0.3, 0.5, 0.05]
  - id: cake-1
    category: cake
    position: [0.3, 0.5, 0.15]
    rests_on: stand-1
    kind: birthday
    state: one slice missing
  - id: knife-1
    category: cake knife
    position: [0.28, 0.3, 0.01]
  - id: lighter-1
    category: lighter
    position: [0.4, 0.3, 0.01]
  - id: envelope-1
    category: envelope
    position: [0.05, 0.15, 0.003]
  - id: card-1
    category: card
    position: [0.05, 0.15, 0.003]
    in: envelope-1
