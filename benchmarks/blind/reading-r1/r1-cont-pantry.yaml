name: r1-cont-pantry
batch: reading-r1
style: containers
description: "On the kitchen table: a jar of honey, a bowl with three apples in it, two tins of tomatoes, and a bag of flour. There's also a basket with two pears in it, behind the bowl."
requests:
  - text: "an apple"
    targets: ["apple-1", "apple-2", "apple-3"]
  - text: "a tin of tomatoes"
    targets: ["tin-1", "tin-2"]
  - text: "the honey"
    targets: ["jar-1"]
  - text: "a banana"
    targets: []
objects:
  - {id: "jar-1", category: "jar", position: [-0.35, 0.35, 0.06], contents: "honey"}
  - {id: "bowl-1", category: "bowl", position: [-0.1, 0.35, 0.04]}
  - {id: "apple-1", category: "apple", position: [-0.13, 0.34, 0.05], in: "bowl-1"}
  - {id: "apple-2", category: "apple", position: [-0.07, 0.34, 0.05], in: "bowl-1"}
  - {id: "apple-3", category: "apple", position: [-0.1, 0.38, 0.06], in: "bowl-1"}
  - {id: "tin-1", category: "tin", position: [0.12, 0.35, 0.05], contents: "tomato"}
  - {id: "tin-2", category: "tin", position: [0.2, 0.35, 0.05], contents: "tomato"}
  - {id: "bag-1", category: "bag", position: [0.38, 0.4, 0.08], contents: "flour"}
  - {id: "basket-1", category: "basket", position: [-0.1, 0.6, 0.05]}
  - {id: "pear-1", category: "pear", position: [-0.13, 0.6, 0.06], in: "basket-1"}
  - {id: "pear-2", category: "pear", position: [-0.07, 0.6, 0.06], in: "basket-1"}
