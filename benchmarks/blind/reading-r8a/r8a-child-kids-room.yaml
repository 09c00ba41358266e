name: r8a-child-kids-room
batch: "reading-r8a"
style: "child"
description: >
  My table has my unicorn that is pink and a purple one too. And my pencils. There is the red
  pencil and the blue pencil and the green one is broken because Max sat on it. My piggy bank is at
  the back and it has money in it but I dont know how much. There is a cup with juice my mum gave
  me. And a rock I found at the park its the best rock ever.
requests:
  - text: can you give her the pink unicorn
    targets: [unicorn-1]
  - text: a unicorn
    targets: [unicorn-1, unicorn-2]
  - text: a pencil that isn't broken
    targets: [pencil-1, pencil-2]
  - text: bring her the juice
    targets: [cup-1]
  - text: the rock from the park
    targets: [rock-1]
  - text: the piggy bank
    targets: [piggy-bank-1]
objects:
  - {id: unicorn-1, category: unicorn, position: [-0.25, 0.30, 0.06], color: pink}
  - {id: unicorn-2, category: unicorn, position: [-0.12, 0.32, 0.06], color: purple}
  - {id: pencil-1, category: pencil, position: [0.05, 0.15, 0.005], color: red}
  - {id: pencil-2, category: pencil, position: [0.10, 0.15, 0.005], color: blue}
  - {id: pencil-3, category: pencil, position: [0.15, 0.15, 0.005], color: green, state: broken}
  - {id: piggy-bank-1, category: piggy bank, position: [0.00, 0.60, 0.07], contents: money}
  - {id: cup-1, category: cup, position: [0.30, 0.30, 0.05], contents: juice}
  - {id: rock-1, category: rock, position: [0.25, 0.15, 0.02]}
