name: r1-digits-fruit
batch: reading-r1
style: digits
description: "Half a dozen oranges in a bowl, 2 bananas next to the bowl, a couple of kiwis, and one melon at the back."
requests:
  - text: "an orange"
    targets: ["orange-1", "orange-2", "orange-3", "orange-4", "orange-5", "orange-6"]
  - text: "a kiwi"
    targets: ["kiwi-1", "kiwi-2"]
  - text: "the melon"
    targets: ["melon-1"]
  - text: "a pear"
    targets: []
objects:
  - {id: "bowl-1", category: "bowl", position: [-0.1, 0.4, 0.05]}
  - {id: "orange-1", category: "orange", position: [-0.14, 0.37, 0.05], in: "bowl-1"}
  - {id: "orange-2", category: "orange", position: [-0.06, 0.37, 0.05], in: "bowl-1"}
  - {id: "orange-3", category: "orange", position: [-0.14, 0.43, 0.05], in: "bowl-1"}
  - {id: "orange-4", category: "orange", position: [-0.06, 0.43, 0.05], in: "bowl-1"}
  - {id: "orange-5", category: "orange", position: [-0.1, 0.4, 0.1], in: "bowl-1"}
  - {id: "orange-6", category: "orange", position: [-0.1, 0.34, 0.09], in: "bowl-1"}
  - {id: "banana-1", category: "banana", position: [0.1, 0.38, 0.02]}
  - {id: "banana-2", category: "banana", position: [0.1, 0.43, 0.02]}
  - {id: "kiwi-1", category: "kiwi", position: [0.25, 0.3, 0.025]}
  - {id: "kiwi-2", category: "kiwi", position: [0.3, 0.3, 0.025]}
  - {id: "melon-1", category: "melon", position: [0.0, 0.7, 0.08]}
