name: r11a-child-breakfast
batch: "reading-r11a"
style: "child"
description: >
  Its breakfast. I am Mia and I am 7. I have a bowl with cereal and my brother has a
  bowl with cereal to but his is the star bowl. There is milk in the big bottle. There
  is 2 bananas and one is all brown and yucky. Daddys coffee is at the back its HOT
  dont touch it. And theres my spoon its the one with the bear on it.
requests:
  - text: "Mia's bowl"
    targets: [bowl-1]
  - text: "the bowl with stars on it"
    targets: [bowl-2]
  - text: "a banana that isn't brown"
    targets: [banana-2]
  - text: "a banana"
    targets: [banana-1, banana-2]
  - text: "the milk"
    targets: [bottle-1]
  - text: "Daddy's coffee"
    targets: [mug-1]
  - text: "the bear spoon"
    targets: [spoon-1]
objects:
  - id: bowl-1
    category: bowl
    position: [-0.15, 0.2, 0.04]
    contents: cereal
    owner: mia
  - id: bowl-2
    category: bowl
    position: [0.2, 0.2, 0.04]
    contents: cereal
    owner: brother
    pattern: stars
  - id: bottle-1
    category: bottle
    position: [0.0, 0.45, 0.12]
    contents: milk
    size: big
  - id: banana-1
    category: banana
    position: [-0.35, 0.45, 0.02]
    color: brown
  - id: banana-2
    category: banana
    position: [-0.3, 0.5, 0.02]
  - id: mug-1
    category: mug
    position: [0.1, 0.75, 0.05]
    contents: coffee
    owner: daddy
    state: hot
  - id: spoon-1
    category: spoon
    position: [-0.02, 0.15, 0.005]
    pattern: bear
