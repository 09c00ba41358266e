name: r11b-child-breakfast
batch: "reading-r11b"
style: "child"
description: >
  Its breakfast. Mummy has her coffee cup and its HOT dont touch it. My bowl has the hoops
  cereal with milk. Daddys toast is on a plate and he put too much butter on it, yuck.
  There is two spoons, a big one and a little one and the little one is mine. The milk is
  in the jug. And there is a banana that is going brown and nobody wants it not even me.
requests:
  - text: a spoon please
    targets: [spoon-1, spoon-2]
  - text: the little spoon
    targets: [spoon-2]
  - text: daddy's toast
    targets: [toast-1]
  - text: bring me the plate
    targets: [plate-1]
  - text: the milk jug
    targets: [jug-1]
  - text: pass me the banana
    targets: [banana-1]
objects:
  - {id: cup-1, category: cup, position: [-0.3, 0.35, 0.05], owner: mummy, contents: coffee, state: hot}
  - {id: bowl-1, category: bowl, position: [0.0, 0.15, 0.04], owner: child, contents: cereal with milk}
  - {id: plate-1, category: plate, position: [0.3, 0.35, 0.01], owner: daddy}
  - {id: toast-1, category: toast, position: [0.3, 0.35, 0.025], rests_on: plate-1, owner: daddy, state: too much butter}
  - {id: spoon-1, category: spoon, position: [-0.12, 0.12, 0.01], size: 2}
  - {id: spoon-2, category: spoon, position: [0.12, 0.12, 0.01], size: 1, owner: child}
  - {id: jug-1, category: jug, position: [0.0, 0.5, 0.08], contents: milk}
  - {id: banana-1, category: banana, position: [0.45, 0.2, 0.02], state: going brown}
