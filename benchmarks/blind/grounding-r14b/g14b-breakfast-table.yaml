name: g14b-breakfast-table
batch: "grounding-r14b"
description: >
  A breakfast table with a box of Cheerios, a bowl of hot oatmeal, a carton of
  orange juice, a glass of milk, a jar of Nutella, a jar of strawberry jam, a
  butter dish with butter in it, a toaster with two slices of bread in it, a
  butter knife, a banana, and a steaming mug of English breakfast tea.
requests:
  - text: "I want to butter my toast, hand me something to do it with."
    kind: use
    targets: [knife-1]
  - text: "Is there Nutella? Pass it."
    kind: brand
    targets: [jar-1]
  - text: "Something to put on my toast that isn't chocolatey."
    kind: negation
    targets: [jar-2, butter-dish-1]
  - text: "Are those slices done? Grab them for me."
    kind: reference
    targets: [bread-1, bread-2]
    why: "The slices are the bread in the toaster."
  - text: "Juice or milk, I'm easy."
    kind: alternative
    targets: [carton-1, glass-1]
  - text: "Something hot, please."
    kind: property
    targets: [bowl-1, mug-1]
  - text: "A drink with no caffeine that isn't dairy."
    kind: combined
    targets: [carton-1]
    why: "Milk is dairy and the tea has caffeine; orange juice fits."
  - text: "I'd like some cereal."
    kind: category
    targets: [box-1, bowl-1]
    why: "Cheerios is a cereal and oatmeal is a hot cereal."
objects:
  - id: box-1
    category: box
    brand: cheerios
    contents: cereal
    position: [-0.45, 0.50, 0.15]
  - id: bowl-1
    category: bowl
    contents: oatmeal
    state: hot
    position: [-0.25, 0.25, 0.04]
  - id: carton-1
    category: carton
    contents: orange juice
    position: [-0.30, 0.45, 0.11]
  - id: glass-1
    category: glass
    contents: milk
    position: [-0.12, 0.30, 0.07]
  - id: jar-1
    category: jar
    brand: nutella
    contents: hazelnut spread
    position: [0.00, 0.40, 0.06]
  - id: jar-2
    category: jar
    contents: jam
    flavor: strawberry
    position: [0.08, 0.40, 0.06]
  - id: butter-dish-1
    category: butter dish
    contents: butter
    position: [0.18, 0.35, 0.03]
  - id: toaster-1
    category: toaster
    position: [0.40, 0.55, 0.10]
  - id: bread-1
    category: bread
    kind: slice
    in: toaster-1
    position: [0.38, 0.55, 0.14]
  - id: bread-2
    category: bread
    kind: slice
    in: toaster-1
    position: [0.42, 0.55, 0.14]
  - id: knife-1
    category: knife
    kind: butter knife
    position: [0.10, 0.18, 0.01]
  - id: banana-1
    category: banana
    position: [0.30, 0.25, 0.02]
  - id: mug-1
    category: mug
    contents: english breakfast tea
    state: hot
    position: [-0.05, 0.18, 0.05]
