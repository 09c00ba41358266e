name: g6b-breakfast-table
batch: "grounding-r6b"
description: >
  The breakfast table has a bowl of Cheerios that was just topped up with
  milk, a box of Froot Loops, a carton of 2% milk, a jug of orange juice, two
  slices of toast on a plate, a jar of Nutella, a tub of butter, a jar of
  Smucker's strawberry jam, a boiled egg, a mug of hot cocoa, a banana and a
  butter knife.
requests:
  - text: "Any cereal left?"
    kind: category
    targets: [bowl-1, box-1]
  - text: "Pass the Skippy, would you?"
    kind: brand
    targets: []
    why: There is no Skippy or any peanut butter.
  - text: "I'm craving something chocolatey."
    kind: property
    targets: [jar-1, mug-1]
  - text: "A spread that isn't chocolate."
    kind: negation
    targets: [tub-1, jar-2]
  - text: "Something to spread jam on my toast with."
    kind: use
    targets: [knife-1]
  - text: "I'm starving and the bus comes in five minutes."
    kind: need
    targets: [bowl-1, box-1, toast-1, toast-2, egg-1, banana-1]
    why: Anything ready to eat would do.
  - text: "Milk or juice, whatever's open."
    kind: alternative
    targets: [carton-1, jug-1]
  - text: "The bowl I just poured the milk into, slide it over here."
    kind: reference
    targets: [bowl-1]
objects:
  - id: bowl-1
    category: bowl
    brand: cheerios
    contents: cereal with milk
    position: [-0.30, 0.20, 0.04]
  - id: box-1
    category: box
    brand: froot loops
    contents: cereal
    position: [-0.40, 0.45, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    fat: "2%"
    position: [-0.20, 0.45, 0.12]
  - id: jug-1
    category: jug
    contents: orange juice
    position: [-0.05, 0.50, 0.12]
  - id: plate-1
    category: plate
    position: [0.05, 0.20, 0.01]
  - id: toast-1
    category: toast
    rests_on: plate-1
    position: [0.03, 0.20, 0.02]
  - id: toast-2
    category: toast
    rests_on: plate-1
    position: [0.07, 0.21, 0.02]
  - id: jar-1
    category: jar
    brand: nutella
    contents: chocolate hazelnut spread
    position: [0.18, 0.35, 0.06]
  - id: tub-1
    category: tub
    contents: butter
    position: [0.25, 0.30, 0.03]
  - id: jar-2
    category: jar
    brand: "smucker's"
    contents: jam
    flavor: strawberry
    position: [0.32, 0.38, 0.06]
  - id: egg-1
    category: egg
    state: boiled
    position: [0.20, 0.12, 0.03]
  - id: mug-1
    category: mug
    contents: hot cocoa
    state: hot
    position: [0.40, 0.18, 0.05]
  - id: banana-1
    category: banana
    position: [0.48, 0.35, 0.02]
  - id: knife-1
    category: butter knife
    position: [0.12, 0.06, 0.01]
