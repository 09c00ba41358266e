name: r8a-child-breakfast
batch: "reading-r8a"
style: "child"
description: >
  Its breakfast time. I have cereal in my bowl, the bowl with the cat on it. Daddy has toast on a
  plate and the jam. The jam is strawberry its the red one. There is a honey one too but I dont
  like honey its yucky. Theres two spoons a big one and a little one and the little one is mine.
  The milk carton is at the front.
requests:
  - text: the little spoon
    targets: [spoon-2]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: pass the strawberry jam
    targets: [jar-1]
  - text: the honey
    targets: [jar-2]
  - text: daddy's toast
    targets: [toast-1]
  - text: can I have the plate
    targets: [plate-1]
  - text: the milk
    targets: [carton-1]
objects:
  - {id: bowl-1, category: bowl, position: [-0.20, 0.35, 0.04], pattern: cat, contents: cereal}
  - {id: plate-1, category: plate, position: [0.25, 0.40, 0.01]}
  - {id: toast-1, category: toast, position: [0.25, 0.40, 0.025], rests_on: plate-1}
  - {id: jar-1, category: jar, position: [0.05, 0.55, 0.05], contents: jam, flavor: strawberry, color: red}
  - {id: jar-2, category: jar, position: [0.15, 0.58, 0.05], contents: honey}
  - {id: spoon-1, category: spoon, position: [-0.05, 0.30, 0.01], size: 2}
  - {id: spoon-2, category: spoon, position: [-0.08, 0.25, 0.01], size: 1}
  - {id: carton-1, category: carton, position: [0.00, 0.12, 0.10], contents: milk}
