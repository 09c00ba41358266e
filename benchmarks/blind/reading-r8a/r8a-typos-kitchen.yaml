name: r8a-typos-kitchen
batch: "reading-r8a"
style: "typos"
description: >
  Theres a bowl of cereal on the lft side and a cofee mug next to it (the mug is greeen). Two
  slices of toast on a plate in the midle. Also a butter knfie, the buter dish, and the sugr bowl
  with a spoon in it. Orange juce in a tall glass at teh back.
requests:
  - text: the green mug
    targets: [mug-1]
  - text: a slice of toast
    targets: [toast-1, toast-2]
  - text: pass the sugar bowl
    targets: [sugar-bowl-1]
  - text: the spoon
    targets: [spoon-1]
  - text: my orange juice
    targets: [glass-1]
  - text: the plate
    targets: [plate-1]
  - text: the butter
    targets: [butter-dish-1]
objects:
  - {id: bowl-1, category: bowl, position: [-0.35, 0.30, 0.04], contents: cereal}
  - {id: mug-1, category: mug, position: [-0.20, 0.30, 0.05], kind: coffee, color: green}
  - {id: plate-1, category: plate, position: [0.00, 0.30, 0.01]}
  - {id: toast-1, category: toast, position: [-0.03, 0.30, 0.025], rests_on: plate-1}
  - {id: toast-2, category: toast, position: [0.03, 0.30, 0.025], rests_on: plate-1}
  - {id: knife-1, category: knife, position: [0.15, 0.22, 0.01], kind: butter}
  - {id: butter-dish-1, category: butter dish, position: [0.25, 0.35, 0.03]}
  - {id: sugar-bowl-1, category: sugar bowl, position: [0.35, 0.45, 0.04]}
  - {id: spoon-1, category: spoon, position: [0.35, 0.45, 0.06], in: sugar-bowl-1}
  - {id: glass-1, category: glass, position: [0.00, 0.65, 0.08], contents: orange juice, height: tall}
