name: g9b-breakfast-table
batch: "grounding-r9b"
description: >
  A breakfast table. There is a box of Cheerios, a box of Frosted Flakes, a
  carton of milk, and an empty cereal bowl with a spoon in it. A glass of orange
  juice and a cup of black coffee stand by the toaster. A plate has two slices
  of buttered toast, next to a jar of Smucker's strawberry jam and a honey bear.
  A banana and a grapefruit half are at the far side.
requests:
  - text: some cereal, not the sugary one
    kind: combined
    targets: [box-1]
  - text: something sweet to put on my toast
    kind: property
    targets: [jar-1, bottle-1]
  - text: my coffee's too strong, pass me that carton
    kind: reference
    targets: [carton-1]
  - text: the Frosted Flakes
    kind: brand
    targets: [box-2]
  - text: juice or coffee, either one's good
    kind: alternative
    targets: [glass-1, cup-1]
  - text: a piece of fruit that's not the grapefruit
    kind: negation
    targets: [banana-1]
  - text: is there any syrup for pancakes
    kind: category
    targets: []
    why: there is honey and jam but no syrup, and no pancakes
objects:
  - {id: box-1, category: cereal box, brand: cheerios, position: [-0.35, 0.40, 0.15]}
  - {id: box-2, category: cereal box, brand: frosted flakes, position: [-0.20, 0.40, 0.15]}
  - {id: carton-1, category: carton, contents: milk, position: [-0.05, 0.40, 0.12]}
  - {id: bowl-1, category: bowl, state: empty, position: [-0.15, 0.15, 0.04]}
  - {id: spoon-1, category: spoon, in: bowl-1, position: [-0.15, 0.15, 0.05]}
  - {id: glass-1, category: glass, contents: orange juice, position: [0.10, 0.25, 0.07]}
  - {id: cup-1, category: cup, contents: black coffee, position: [0.20, 0.25, 0.05]}
  - {id: plate-1, category: plate, position: [0.05, 0.10, 0.01]}
  - {id: toast-1, category: toast, state: buttered, rests_on: plate-1, position: [0.03, 0.10, 0.02]}
  - {id: toast-2, category: toast, state: buttered, rests_on: plate-1, position: [0.07, 0.10, 0.02]}
  - {id: jar-1, category: jar, brand: smucker's, contents: jam, flavor: strawberry, position: [0.25, 0.10, 0.06]}
  - {id: bottle-1, category: honey bear, contents: honey, position: [0.32, 0.12, 0.07]}
  - {id: banana-1, category: banana, position: [0.35, 0.45, 0.02]}
  - {id: grapefruit-1, category: grapefruit, state: halved, position: [0.45, 0.45, 0.04]}
