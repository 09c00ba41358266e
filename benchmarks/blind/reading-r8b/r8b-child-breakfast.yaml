name: r8b-child-breakfast
batch: "reading-r8b"
style: "child"
description: >
  At breakfast there is my bowl with cereal in it, the chocolate one. And
  daddys coffee cup which I am NOT allowed to touch because its hot hot hot.
  There is two bananas one is yellow and one is all spotty and yucky. My spoon
  is the one with the elephant on it and theres another spoon thats just a
  normal one. And the milk.
requests:
  - text: the spotty banana
    targets: [banana-2]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: his elephant spoon
    targets: [spoon-1]
  - text: pass the milk
    targets: [milk-1]
  - text: a banana please
    targets: [banana-1, banana-2]
  - text: the orange juice
    targets: []
objects:
  - id: bowl-1
    category: bowl
    contents: cereal
    flavor: chocolate
    position: [0.0, 0.2, 0.04]
  - id: cup-1
    category: cup
    contents: coffee
    state: hot
    position: [0.35, 0.5, 0.05]
  - id: banana-1
    category: banana
    color: yellow
    position: [-0.3, 0.45, 0.02]
  - id: banana-2
    category: banana
    pattern: spotty
    position: [-0.25, 0.5, 0.02]
  - id: spoon-1
    category: spoon
    pattern: elephant
    position: [0.12, 0.15, 0.005]
  - id: spoon-2
    category: spoon
    position: [0.3, 0.25, 0.005]
  - id: milk-1
    category: milk
    position: [0.05, 0.55, 0.1]
