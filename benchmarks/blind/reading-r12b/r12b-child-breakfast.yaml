name: r12b-child-breakfast
batch: "reading-r12b"
style: "child"
description: >
  Me and my brother are having breakfast. I have a bowl of cereal and he has a
  plate with toast on it and the toast has jam. There are two spoons a big one
  and a little one and the little one is mine. Theres a banana that has brown
  spots on it, yuck. The orange juice is in the jug. And mummys coffee is there
  too but DONT touch it its really hot!!
requests:
  - text: the little spoon
    targets: [spoon-2]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: my brother's toast
    targets: [toast-1]
  - text: pass the orange juice
    targets: [jug-1]
  - text: bring Mummy her coffee
    targets: [mug-1]
  - text: can I have the banana
    targets: [banana-1]
objects:
  - id: bowl-1
    category: bowl
    position: [-0.2, 0.2, 0.04]
    contents: cereal
  - id: plate-1
    category: plate
    position: [0.25, 0.22, 0.01]
  - id: toast-1
    category: toast
    position: [0.25, 0.22, 0.025]
    rests_on: plate-1
    topping: jam
  - id: spoon-1
    category: spoon
    position: [0.05, 0.15, 0.005]
    size: 2
  - id: spoon-2
    category: spoon
    position: [-0.05, 0.12, 0.005]
    size: 1
  - id: banana-1
    category: banana
    position: [0.0, 0.45, 0.02]
    spots: brown
  - id: jug-1
    category: jug
    position: [-0.25, 0.5, 0.1]
    contents: orange juice
  - id: mug-1
    category: mug
    position: [0.35, 0.55, 0.05]
    contents: coffee
    state: hot
    owner: mummy
