name: g4a-breakfast-table
batch: "grounding-r4a"
description: >
  A breakfast table with a box of Cheerios, a box of Froot Loops, a carton of
  milk, a bowl someone has just poured some milk into, a jar of Nutella, a jar
  of strawberry jam, a plate with two slices of toast on it, a butter knife, a
  French press of hot coffee, a glass of orange juice and a banana.
requests:
  - text: I just splashed the milk in it, pass it here so I can add the cereal
    kind: reference
    targets: [bowl-1]
  - text: Cheerios or Froot Loops, I'm not fussy
    kind: alternative
    targets: [box-1, box-2]
  - text: I want something sweet
    kind: property
    targets: [box-2, jar-1, jar-2, banana-1, glass-1]
    why: Froot Loops, Nutella, jam, the banana and orange juice are all sweet; plain Cheerios hardly are
  - text: something sweet for my toast that isn't chocolatey
    kind: combined
    targets: [jar-2]
  - text: the Nutella, please
    kind: brand
    targets: [jar-1]
  - text: I need something to spread with
    kind: use
    targets: [knife-1]
  - text: I can barely keep my eyes open this morning
    kind: need
    targets: [press-1]
  - text: is there any fruit?
    kind: category
    targets: [banana-1]
    why: the jam and the juice are made from fruit but are not fruit themselves
objects:
  - id: box-1
    category: box
    brand: cheerios
    contents: cereal
    position: [-0.45, 0.45, 0.15]
  - id: box-2
    category: box
    brand: froot loops
    contents: cereal
    position: [-0.32, 0.45, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    position: [-0.20, 0.40, 0.12]
  - id: bowl-1
    category: bowl
    contents: milk
    position: [-0.10, 0.15, 0.04]
  - id: jar-1
    category: jar
    brand: nutella
    contents: chocolate hazelnut spread
    position: [0.10, 0.40, 0.06]
  - id: jar-2
    category: jar
    contents: jam
    flavor: strawberry
    position: [0.18, 0.40, 0.06]
  - id: plate-1
    category: plate
    position: [0.15, 0.15, 0.01]
  - id: toast-1
    category: toast
    rests_on: plate-1
    position: [0.13, 0.15, 0.02]
  - id: toast-2
    category: toast
    rests_on: plate-1
    position: [0.17, 0.15, 0.02]
  - id: knife-1
    category: butter knife
    position: [0.28, 0.12, 0.01]
  - id: press-1
    category: french press
    contents: coffee
    state: hot
    position: [0.40, 0.45, 0.12]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.35, 0.25, 0.07]
  - id: banana-1
    category: banana
    position: [-0.35, 0.20, 0.02]
