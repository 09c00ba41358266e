name: g9a-breakfast-table
batch: "grounding-r9a"
description: >
  A breakfast table with a box of Cheerios, a bottle of milk, a jar of Nutella,
  a jar of strawberry jam, a plate of buttered toast, a bowl of oranges with
  three oranges in it, a pot of Greek yoghurt, a teapot, an empty bowl, and a
  butter knife.
requests:
  - text: a cereal
    kind: category
    targets: [cereal-1]
  - text: something sweet to put on my toast
    kind: use
    targets: [nutella-1, jam-1]
  - text: I'll have the Nutella
    kind: brand
    targets: [nutella-1]
  - text: a spread that doesn't have chocolate in it
    kind: negation
    targets: [jam-1]
    why: Nutella is a chocolate spread; the jam isn't
  - text: grab one of those oranges for me
    kind: reference
    targets: [orange-1, orange-2, orange-3]
  - text: something dairy
    kind: category
    targets: [milk-1, yoghurt-1]
  - text: the empty bowl, not the one with fruit
    kind: combined
    targets: [bowl-2]
objects:
  - {id: cereal-1, category: cereal box, brand: cheerios, position: [-0.40, 0.40, 0.15]}
  - {id: milk-1, category: bottle, contents: milk, position: [-0.25, 0.35, 0.12]}
  - {id: nutella-1, category: jar, brand: nutella, contents: chocolate spread, position: [-0.10, 0.30, 0.05]}
  - {id: jam-1, category: jar, contents: jam, flavor: strawberry, position: [0.00, 0.32, 0.05]}
  - {id: toast-1, category: plate, contents: toast, state: buttered, position: [0.10, 0.15, 0.02]}
  - {id: bowl-1, category: bowl, contents: oranges, position: [0.25, 0.40, 0.05]}
  - {id: orange-1, category: orange, in: bowl-1, position: [0.23, 0.40, 0.07]}
  - {id: orange-2, category: orange, in: bowl-1, position: [0.27, 0.40, 0.07]}
  - {id: orange-3, category: orange, in: bowl-1, position: [0.25, 0.43, 0.09]}
  - {id: yoghurt-1, category: yoghurt, kind: greek, position: [0.35, 0.30, 0.04]}
  - {id: teapot-1, category: teapot, position: [0.45, 0.45, 0.10]}
  - {id: bowl-2, category: bowl, state: empty, position: [-0.05, 0.15, 0.03]}
  - {id: knife-1, category: butter knife, position: [0.15, 0.10, 0.01]}
