name: r4a-child-breakfast
batch: "reading-r4a"
style: "child"
description: >
  This is the breakfast table. I have my bowl with cereal in it, it's the
  chocolate kind, and my spoon is in it. Mommy has a cup of coffee and its HOT
  dont touch it!!! Daddys phone is there. There is two bananas, a big one and a
  little one. And the milk. I spilled milk but I wiped it up all by myself.
requests:
  - text: "the little banana"
    targets: [banana-2]
  - text: "a banana"
    targets: [banana-1, banana-2]
  - text: "mommy's coffee"
    targets: [cup-1]
  - text: "the spoon"
    targets: [spoon-1]
  - text: "daddy's phone"
    targets: [phone-1]
  - text: "can I have the orange juice"
    targets: []
objects:
  - id: bowl-1
    category: bowl
    position: [0.0, 0.25, 0.04]
    contents: chocolate cereal
  - id: spoon-1
    category: spoon
    position: [0.02, 0.25, 0.06]
    in: bowl-1
  - id: cup-1
    category: cup
    position: [0.35, 0.4, 0.05]
    contents: coffee
    state: hot
    owner: mommy
  - id: phone-1
    category: phone
    position: [-0.35, 0.4, 0.005]
    owner: daddy
  - id: banana-1
    category: banana
    position: [-0.1, 0.55, 0.02]
    size: 2
  - id: banana-2
    category: banana
    position: [0.0, 0.55, 0.02]
    size: 1
  - id: milk-1
    category: milk
    position: [0.2, 0.6, 0.1]
