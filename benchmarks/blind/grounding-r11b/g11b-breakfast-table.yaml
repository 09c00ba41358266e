name: g11b-breakfast-table
batch: "grounding-r11b"
description: >
  A breakfast table with a box of Cheerios, a carton of milk, a carton of
  Tropicana orange juice, an empty bowl, a bowl of hot oatmeal, a plate of
  toast, a jar of Smucker's strawberry jam, a butter dish with butter in it, a
  butter knife, a spoon, a mug of hot cocoa, a banana and an orange.
requests:
  - text: "Could I have a piece of fruit?"
    kind: category
    targets: [banana-1, orange-1]
  - text: "What do I spread the jam with?"
    kind: use
    targets: [knife-1]
  - text: "Anything with vitamin C in it?"
    kind: property
    targets: [carton-2, orange-1]
    why: "Orange juice and the orange are the obvious vitamin C sources."
  - text: "The kids want cereal and there's nothing to pour it into."
    kind: need
    targets: [bowl-1]
    why: "Only the empty bowl is free; the other has oatmeal in it."
  - text: "OJ or cocoa, I'm not fussy."
    kind: alternative
    targets: [carton-2, mug-1]
  - text: "Something for my toast, but not the butter."
    kind: negation
    targets: [jar-1]
  - text: "Something hot to drink that isn't chocolate."
    kind: combined
    targets: []
    why: "The cocoa is the only hot drink."
  - text: "Pass the Cheerios, please."
    kind: brand
    targets: [box-1]
objects:
  - id: box-1
    category: box
    brand: "cheerios"
    contents: cereal
    position: [-0.40, 0.45, 0.13]
  - id: carton-1
    category: carton
    contents: milk
    position: [-0.25, 0.45, 0.12]
  - id: carton-2
    category: carton
    brand: "tropicana"
    contents: orange juice
    position: [-0.12, 0.45, 0.12]
  - id: bowl-1
    category: bowl
    state: empty
    position: [-0.20, 0.20, 0.04]
  - id: bowl-2
    category: bowl
    contents: oatmeal
    state: hot
    position: [0.05, 0.18, 0.04]
  - id: plate-1
    category: plate
    contents: toast
    position: [0.25, 0.20, 0.02]
  - id: jar-1
    category: jar
    brand: "smucker's"
    contents: jam
    flavor: strawberry
    position: [0.20, 0.40, 0.06]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.32, 0.38, 0.03]
  - id: knife-1
    category: butter knife
    position: [0.38, 0.15, 0.01]
  - id: spoon-1
    category: spoon
    position: [0.12, 0.10, 0.01]
  - id: mug-1
    category: mug
    contents: hot cocoa
    state: hot
    position: [-0.35, 0.15, 0.05]
  - id: banana-1
    category: banana
    position: [0.00, 0.55, 0.02]
  - id: orange-1
    category: orange
    position: [0.10, 0.55, 0.04]
