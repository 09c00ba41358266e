name: g13a-coffee-station
batch: "grounding-r13a"
description: >
  A coffee station on the counter: a Nespresso machine, a mug of hot black
  coffee, an empty white mug, a carton of Oatly oat milk, a small jug of whole
  milk, a bowl of sugar, a box of Splenda packets, a teaspoon, a box of
  Twinings English Breakfast tea bags, an electric kettle, a plate with a
  croissant on it and a pack of Biscoff cookies.
requests:
  - text: "The Oatly, please."
    kind: brand
    targets: [carton-1]
  - text: "Could you pass the milk?"
    kind: category
    targets: [carton-1, jug-1]
    why: "oat milk counts as milk for most people"
  - text: "Milk, but not the oat stuff."
    kind: negation
    targets: [jug-1]
  - text: "I'm dragging today, I need a pick-me-up."
    kind: need
    targets: [mug-1, box-2]
    why: "coffee is ready now; the breakfast tea has caffeine too"
  - text: "What can I stir this with?"
    kind: use
    targets: [spoon-1]
  - text: "Careful, that one's still hot — bring it over anyway."
    kind: reference
    targets: [mug-1]
  - text: "A croissant or a cookie, whichever's easier."
    kind: alternative
    targets: [croissant-1, pack-1]
  - text: "A sweetener that won't add any calories."
    kind: combined
    targets: [box-1]
objects:
  - id: machine-1
    category: coffee machine
    brand: nespresso
    position: [-0.45, 0.6, 0.15]
  - id: mug-1
    category: mug
    contents: black coffee
    state: hot
    position: [-0.3, 0.3, 0.05]
  - id: mug-2
    category: mug
    color: white
    state: empty
    position: [-0.2, 0.3, 0.05]
  - id: carton-1
    category: carton
    brand: oatly
    contents: oat milk
    position: [-0.05, 0.5, 0.12]
  - id: jug-1
    category: jug
    contents: whole milk
    size: small
    position: [0.05, 0.4, 0.06]
  - id: bowl-1
    category: bowl
    contents: sugar
    position: [0.15, 0.35, 0.04]
  - id: box-1
    category: box
    brand: splenda
    contents: sweetener packets
    position: [0.22, 0.45, 0.04]
  - id: spoon-1
    category: teaspoon
    position: [0.0, 0.2, 0.01]
  - id: box-2
    category: box
    brand: twinings
    contents: english breakfast tea bags
    position: [0.3, 0.6, 0.06]
  - id: kettle-1
    category: kettle
    kind: electric
    position: [0.5, 0.65, 0.12]
  - id: plate-1
    category: plate
    position: [0.4, 0.25, 0.01]
  - id: croissant-1
    category: croissant
    position: [0.4, 0.25, 0.04]
    rests_on: plate-1
  - id: pack-1
    category: pack
    brand: biscoff
    contents: cookies
    position: [0.55, 0.35, 0.03]
