name: g10a-breakfast-table
batch: "grounding-r10a"
description: >
  The breakfast table: a box of Cheerios, a bowl that milk was just poured
  into (no cereal in it yet), a jug of milk, a glass of orange juice, a plate
  with two slices of toast, a jar of Nutella, a jar of strawberry jam, a
  butter knife, a spoon, a mug of hot coffee, and a banana.
requests:
  - text: Slide that back over, I haven't added the cereal yet.
    kind: reference
    targets: [bowl-1]
  - text: Nutella when you get a sec?
    kind: brand
    targets: [jar-1]
  - text: Can I have a utensil?
    kind: category
    targets: [knife-1, spoon-1]
  - text: I can barely keep my eyes open this morning.
    kind: need
    targets: [mug-1]
  - text: Anything chocolatey?
    kind: property
    targets: [jar-1]
  - text: Jam or Nutella for my toast.
    kind: alternative
    targets: [jar-1, jar-2]
  - text: Something fruity that isn't in a jar.
    kind: combined
    targets: [glass-1, banana-1]
    why: the orange juice and the banana are fruity; the jam is in a jar
objects:
  - id: box-1
    category: cereal box
    brand: cheerios
    position: [-0.45, 0.50, 0.14]
  - id: bowl-1
    category: bowl
    contents: milk
    position: [-0.30, 0.25, 0.04]
  - id: jug-1
    category: jug
    contents: milk
    position: [-0.30, 0.50, 0.11]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [-0.15, 0.35, 0.06]
  - id: plate-1
    category: plate
    position: [0.00, 0.20, 0.01]
  - id: toast-1
    category: toast
    rests_on: plate-1
    position: [-0.03, 0.20, 0.02]
  - id: toast-2
    category: toast
    rests_on: plate-1
    position: [0.03, 0.20, 0.02]
  - id: jar-1
    category: jar
    brand: nutella
    contents: hazelnut spread
    position: [0.12, 0.45, 0.06]
  - id: jar-2
    category: jar
    contents: jam
    flavor: strawberry
    position: [0.20, 0.45, 0.06]
  - id: knife-1
    category: butter knife
    position: [0.15, 0.15, 0.005]
  - id: spoon-1
    category: spoon
    position: [0.20, 0.15, 0.005]
  - id: mug-1
    category: mug
    contents: coffee
    temperature: hot
    position: [0.35, 0.30, 0.05]
  - id: banana-1
    category: banana
    position: [0.48, 0.40, 0.02]
