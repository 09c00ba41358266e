name: "r3a-brands-shop-counter"
style: "brands"
batch: "reading-r3a"
description: >
  Behind the till at the corner shop, the counter has, left to right along the
  back: a tube of Pringles, sour cream and onion; three cans of Red Bull, the
  one on the right is sugar-free; a packet of Haribo Starmix; two Mars bars. At
  the front, a box of Duracell AA batteries in the middle and a Bic lighter on
  the right.
requests:
  - text: "the sugar-free Red Bull"
    targets: ["can-3"]
  - text: "a Mars bar"
    targets: ["bar-1", "bar-2"]
  - text: "the batteries"
    targets: ["box-1"]
  - text: "the Haribo"
    targets: ["packet-1"]
  - text: "a normal Red Bull, not the sugar-free"
    targets: ["can-1", "can-2"]
objects:
  - id: "tube-1"
    category: "tube"
    position: [-0.400, 0.500, 0.120]
    brand: "pringles"
    flavor: "sour cream and onion"
  - id: "can-1"
    category: "can"
    position: [-0.200, 0.500, 0.070]
    brand: "red bull"
  - id: "can-2"
    category: "can"
    position: [-0.140, 0.500, 0.070]
    brand: "red bull"
  - id: "can-3"
    category: "can"
    position: [-0.080, 0.500, 0.070]
    brand: "red bull"
    kind: "sugar-free"
  - id: "packet-1"
    category: "packet"
    position: [0.100, 0.500, 0.020]
    brand: "haribo"
    kind: "starmix"
  - id: "bar-1"
    category: "chocolate bar"
    position: [0.250, 0.500, 0.010]
    brand: "mars"
  - id: "bar-2"
    category: "chocolate bar"
    position: [0.300, 0.500, 0.010]
    brand: "mars"
  - id: "lighter-1"
    category: "lighter"
    position: [0.400, 0.250, 0.010]
    brand: "bic"
  - id: "box-1"
    category: "box"
    position: [0.000, 0.200, 0.020]
    brand: "duracell"
    contents: "aa batteries"
