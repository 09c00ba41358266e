name: g12b-breakfast-table
batch: "grounding-r12b"
description: >
  A breakfast table. There's a box of Cheerios, a box of Frosted Flakes, a jug
  of milk, a glass of orange juice, a glass of apple juice, a mug of black
  coffee, a teapot of Earl Grey, a plate of buttered toast, a jar of Nutella, a
  jar of strawberry jam, a butter knife, a banana, and a bowl of cereal that
  someone already poured milk on.
requests:
  - text: I'd like some juice
    kind: category
    targets: [glass-1, glass-2]
  - text: a hot drink, no milk in it
    kind: combined
    targets: [mug-1, teapot-1]
    why: the coffee is black and the tea is plain
  - text: I already poured that bowl, give it here before it goes soggy
    kind: reference
    targets: [bowl-1]
  - text: a cereal that isn't the sugary one
    kind: negation
    targets: [box-1]
    why: Frosted Flakes is the sugary one; the poured bowl's cereal is unknown
  - text: what can I spread the jam with?
    kind: use
    targets: [knife-1]
  - text: toast or a banana, whichever
    kind: alternative
    targets: [plate-1, banana-1]
  - text: anything caffeinated on the table?
    kind: property
    targets: [mug-1, teapot-1]
    why: coffee and Earl Grey both have caffeine
  - text: any juice here besides orange or apple?
    kind: negation
    targets: []
    why: the only juices are orange and apple
objects:
  - {id: box-1, category: cereal box, brand: cheerios, position: [-0.50, 0.50, 0.15]}
  - {id: box-2, category: cereal box, brand: frosted flakes, position: [-0.35, 0.50, 0.15]}
  - {id: jug-1, category: jug, contents: milk, position: [-0.20, 0.50, 0.12]}
  - {id: glass-1, category: glass, contents: orange juice, position: [-0.40, 0.25, 0.06]}
  - {id: glass-2, category: glass, contents: apple juice, position: [-0.30, 0.25, 0.06]}
  - {id: mug-1, category: mug, contents: coffee, flavor: black, position: [0.30, 0.25, 0.05]}
  - {id: teapot-1, category: teapot, contents: earl grey tea, position: [0.45, 0.45, 0.09]}
  - {id: plate-1, category: plate, contents: buttered toast, position: [0.10, 0.20, 0.02]}
  - {id: jar-1, category: jar, brand: nutella, position: [0.00, 0.45, 0.06]}
  - {id: jar-2, category: jar, contents: strawberry jam, position: [0.12, 0.45, 0.06]}
  - {id: knife-1, category: butter knife, position: [0.20, 0.15, 0.01]}
  - {id: banana-1, category: banana, position: [0.45, 0.20, 0.02]}
  - {id: bowl-1, category: bowl, contents: cereal with milk, position: [-0.05, 0.15, 0.04]}
