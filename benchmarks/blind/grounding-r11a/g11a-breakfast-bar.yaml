name: g11a-breakfast-bar
batch: "grounding-r11a"
description: >
  A breakfast bar: a box of Cheerios, a carton of oat milk, a carton of whole
  milk, an empty cereal bowl with a spoon in it, two slices of buttered toast
  on a plate, a jar of strawberry jam, a French press of hot coffee, a mug of
  hot English breakfast tea with milk, a glass of apple juice, a blueberry
  muffin, and a hard-boiled egg.
requests:
  - text: "Milk for my cereal, but not from a cow."
    kind: negation
    targets: [carton-1]
  - text: "Coffee or tea, I'll take whatever you grab first."
    kind: alternative
    targets: [press-1, mug-1]
  - text: "I've got a sweet tooth this morning."
    kind: property
    targets: [jar-1, muffin-1, glass-1]
    why: Jam, the muffin and apple juice are the sweet things; plain Cheerios are barely sweet.
  - text: "Hand me the Cheerios box."
    kind: brand
    targets: [box-1]
  - text: "What have we got to spread on toast?"
    kind: use
    targets: [jar-1]
  - text: "That bowl's finished with, take it away, spoon and all."
    kind: reference
    targets: [bowl-1]
  - text: "I'm starving and I have to leave in five minutes."
    kind: need
    targets: [toast-1, toast-2, muffin-1, egg-1, box-1]
    why: Any of the ready food fills the gap; drinks and spreads on their own do not.
  - text: "A drink that isn't dairy and isn't hot."
    kind: combined
    targets: [carton-1, glass-1]
objects:
  - id: box-1
    category: cereal box
    brand: "cheerios"
    position: [-0.45, 0.55, 0.15]
  - id: carton-1
    category: carton
    contents: "oat milk"
    position: [-0.32, 0.50, 0.12]
  - id: carton-2
    category: carton
    contents: "whole milk"
    position: [-0.22, 0.52, 0.12]
  - id: bowl-1
    category: bowl
    state: "empty"
    position: [-0.30, 0.22, 0.04]
  - id: spoon-1
    category: spoon
    in: bowl-1
    position: [-0.30, 0.22, 0.05]
  - id: plate-1
    category: plate
    position: [0.00, 0.25, 0.01]
  - id: toast-1
    category: toast
    state: "buttered"
    rests_on: plate-1
    position: [-0.03, 0.25, 0.02]
  - id: toast-2
    category: toast
    state: "buttered"
    rests_on: plate-1
    position: [0.03, 0.25, 0.02]
  - id: jar-1
    category: jar
    contents: "strawberry jam"
    position: [0.10, 0.45, 0.06]
  - id: press-1
    category: french press
    contents: "coffee"
    state: "hot"
    position: [0.25, 0.55, 0.12]
  - id: mug-1
    category: mug
    contents: "tea with milk"
    kind: "english breakfast"
    state: "hot"
    position: [0.25, 0.30, 0.05]
  - id: glass-1
    category: glass
    contents: "apple juice"
    position: [0.38, 0.35, 0.07]
  - id: muffin-1
    category: muffin
    flavor: "blueberry"
    position: [0.45, 0.20, 0.04]
  - id: egg-1
    category: egg
    state: "hard-boiled"
    position: [0.15, 0.15, 0.03]
