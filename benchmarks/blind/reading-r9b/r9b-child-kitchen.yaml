name: r9b-child-kitchen
batch: "reading-r9b"
style: "child"
description: >
  On the kitchen table there is a bowl of cereal. Its the chocolate kind. Theres a banana too
  and a spoon and my brothers spoon is there too its the one with the bear. And a milk.
requests:
  - text: the bear spoon
    targets: [spoon-2]
  - text: get me a spoon
    targets: [spoon-1, spoon-2]
  - text: the banana
    targets: [banana-1]
  - text: the milk please
    targets: [milk-1]
objects:
  - {id: bowl-1, category: bowl, contents: chocolate cereal, position: [0.0, 0.25, 0.04]}
  - {id: banana-1, category: banana, position: [0.2, 0.3, 0.02]}
  - {id: spoon-1, category: spoon, position: [0.1, 0.15, 0.01]}
  - {id: spoon-2, category: spoon, pattern: bear, owner: brother, position: [-0.15, 0.15, 0.01]}
  - {id: milk-1, category: milk, position: [-0.25, 0.4, 0.1]}
