name: g10b-breakfast-table
batch: "grounding-r10b"
description: >
  A breakfast table with a bowl of Cheerios, a box of Frosted Flakes, a carton
  of milk, a carton of Tropicana orange juice, a glass of orange juice the
  user just poured, a slice of toast on a plate, a jar of Smucker's strawberry
  jam, a jar of honey, a boiled egg in an egg cup, a banana, a hot mug of
  coffee and a butter knife.
requests:
  - text: "Could I have some cereal?"
    kind: category
    targets: [bowl-1, box-1]
  - text: "Could you pass the Smucker's?"
    kind: brand
    targets: [jar-1]
  - text: "A drink that isn't hot and has no caffeine."
    kind: combined
    targets: [carton-1, carton-2, glass-1]
    why: the milk and the orange juice; the coffee is hot and caffeinated.
  - text: "Jam or honey for my toast, please."
    kind: alternative
    targets: [jar-1, jar-2]
  - text: "Pass me back the juice I poured myself."
    kind: reference
    targets: [glass-1]
    why: the user poured the glass, not the carton.
  - text: "Something to spread this with."
    kind: use
    targets: [knife-1]
  - text: "I can't function until I've had my caffeine."
    kind: need
    targets: [mug-1]
  - text: "Is there any fruit other than the banana?"
    kind: negation
    targets: []
    why: the banana is the only piece of fruit; juice and jam are not fruit.
objects:
  - id: bowl-1
    category: bowl
    contents: cereal
    brand: cheerios
    position: [0.00, 0.10, 0.04]
  - id: box-1
    category: box
    contents: cereal
    brand: frosted flakes
    position: [-0.30, 0.50, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    position: [-0.15, 0.45, 0.12]
  - id: carton-2
    category: carton
    brand: tropicana
    contents: orange juice
    position: [0.15, 0.45, 0.12]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.25, 0.15, 0.06]
  - id: plate-1
    category: plate
    position: [-0.25, 0.15, 0.01]
  - id: toast-1
    category: toast
    position: [-0.25, 0.15, 0.02]
    rests_on: plate-1
  - id: jar-1
    category: jar
    brand: "smucker's"
    contents: strawberry jam
    position: [-0.05, 0.30, 0.06]
  - id: jar-2
    category: jar
    contents: honey
    position: [0.05, 0.32, 0.06]
  - id: eggcup-1
    category: egg cup
    position: [0.35, 0.30, 0.03]
  - id: egg-1
    category: egg
    state: boiled
    position: [0.35, 0.30, 0.06]
    in: eggcup-1
  - id: banana-1
    category: banana
    position: [0.45, 0.45, 0.02]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.40, 0.10, 0.05]
  - id: knife-1
    category: butter knife
    position: [-0.10, 0.05, 0.005]
