name: r4b-child-breakfast
batch: "reading-r4b"
style: "child"
description: >
  This is breakfast. My bowl has got Coco Pops in and milk. My brothers bowl is the
  same but his is blue and mine is purple. The toast is on a plate and there is two
  bits, one has butter on and one has got nothing on. Mums cup of tea is at the back
  it is hot dont touch it. And there is the spoon I dropped on the floor it is all
  sticky now.
requests:
  - text: my brother's bowl
    targets: [bowl-2]
  - text: the purple bowl
    targets: [bowl-1]
  - text: the toast with butter
    targets: [toast-1]
  - text: a piece of toast
    targets: [toast-1, toast-2]
  - text: Mum's tea
    targets: [cup-1]
  - text: the sticky spoon
    targets: [spoon-1]
objects:
  - {id: bowl-1, category: bowl, color: purple, contents: coco pops, position: [-0.20, 0.20, 0.04]}
  - {id: bowl-2, category: bowl, color: blue, contents: coco pops, position: [0.20, 0.20, 0.04]}
  - {id: plate-1, category: plate, position: [0.0, 0.40, 0.01]}
  - {id: toast-1, category: toast, topping: butter, rests_on: plate-1, position: [-0.04, 0.40, 0.025]}
  - {id: toast-2, category: toast, topping: nothing, rests_on: plate-1, position: [0.04, 0.40, 0.025]}
  - {id: cup-1, category: cup, contents: tea, state: hot, position: [0.0, 0.70, 0.05]}
  - {id: spoon-1, category: spoon, state: sticky, position: [0.35, 0.25, 0.01]}
