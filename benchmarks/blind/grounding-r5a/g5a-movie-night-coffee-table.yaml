name: g5a-movie-night-coffee-table
batch: "grounding-r5a"
description: >
  Set up for movie night, the coffee table holds a big bowl of buttered
  popcorn, a bag of Nacho Cheese Doritos, a bag of peanut M&M's, a can of
  Pepsi, a can of Mountain Dew, a bottle of Corona, a Roku remote, an Xbox
  controller, a folded grey fleece blanket, an unlit vanilla candle, and a box
  of tissues.
requests:
  - text: "Something chocolatey, please."
    kind: property
    targets: [bag-2]
  - text: "Throw me the Mountain Dew."
    kind: brand
    targets: [can-2]
  - text: "It's freezing in here."
    kind: need
    targets: [blanket-1]
  - text: "A drink, anything but the Pepsi."
    kind: negation
    targets: [can-2, bottle-1]
  - text: "Popcorn or Doritos, you pick."
    kind: alternative
    targets: [bowl-1, bag-1]
  - text: "Pass me a snack, I'm not fussy."
    kind: category
    targets: [bowl-1, bag-1, bag-2]
  - text: "A caffeinated drink that isn't a cola."
    kind: combined
    targets: [can-2]
  - text: "Whose turn is it? Pass me that, I'm playing next."
    kind: reference
    targets: [controller-1]
    why: Playing next means the Xbox controller.
objects:
  - id: bowl-1
    category: bowl
    contents: popcorn
    flavor: buttered
    position: [0.00, 0.40, 0.07]
  - id: bag-1
    category: bag
    brand: doritos
    contents: tortilla chips
    flavor: nacho cheese
    position: [-0.25, 0.35, 0.04]
  - id: bag-2
    category: bag
    brand: m&m's
    contents: peanut chocolate candies
    position: [0.22, 0.35, 0.03]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    position: [-0.40, 0.20, 0.06]
  - id: can-2
    category: can
    brand: mountain dew
    contents: citrus soda
    position: [-0.32, 0.22, 0.06]
  - id: bottle-1
    category: bottle
    brand: corona
    contents: beer
    position: [0.40, 0.20, 0.11]
  - id: remote-1
    category: remote
    brand: roku
    position: [0.10, 0.12, 0.01]
  - id: controller-1
    category: game controller
    brand: xbox
    position: [-0.10, 0.12, 0.02]
  - id: blanket-1
    category: blanket
    material: fleece
    color: grey
    state: folded
    position: [0.45, 0.55, 0.05]
  - id: candle-1
    category: candle
    scent: vanilla
    state: unlit
    position: [-0.45, 0.55, 0.05]
  - id: tissues-1
    category: tissue box
    position: [0.30, 0.60, 0.06]
