name: r13a-brands-kitchen
batch: "reading-r13a"
style: "brands"
description: >
  Kitchen counter: a Heinz ketchup bottle standing upside down, a jar of
  Nutella that's nearly empty, a box of Cheerios, two cans of Heinz baked beans,
  the Brita jug, an open packet of McVitie's digestives, a bottle of Fairy by
  the sink, and the red KitchenAid mixer at the back.
requests:
  - text: "something from Heinz"
    targets: [bottle-1, can-1, can-2]
  - text: "a can of beans"
    targets: [can-1, can-2]
  - text: "the Nutella"
    targets: [jar-1]
  - text: "pass the Fairy"
    targets: [bottle-2]
  - text: "the digestives"
    targets: [packet-1]
  - text: "the cereal"
    targets: [box-1]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.45, 0.30, 0.10]
    brand: heinz
    contents: ketchup
    state: upside down
  - id: jar-1
    category: jar
    position: [-0.30, 0.25, 0.06]
    brand: nutella
    state: nearly empty
  - id: box-1
    category: box
    position: [-0.20, 0.55, 0.15]
    brand: cheerios
  - id: can-1
    category: can
    position: [0.00, 0.30, 0.06]
    brand: heinz
    contents: baked beans
  - id: can-2
    category: can
    position: [0.08, 0.30, 0.06]
    brand: heinz
    contents: baked beans
  - id: jug-1
    category: jug
    position: [0.20, 0.45, 0.13]
    brand: brita
  - id: packet-1
    category: packet
    position: [0.10, 0.15, 0.03]
    brand: mcvitie's
    contents: digestives
    state: open
  - id: bottle-2
    category: bottle
    position: [0.50, 0.25, 0.10]
    brand: fairy
  - id: mixer-1
    category: mixer
    position: [0.35, 0.65, 0.18]
    brand: kitchenaid
    color: red
