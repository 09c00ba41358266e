name: r13b-child-kitchen
batch: "reading-r13b"
style: "child"
description: >
  At breakfast the table has got my bowl with cereal in it and there's a spoon in
  my bowl. The milk bottle is next to it. Daddys coffee is in his big mug and its
  hot so dont touch it!!! Theres toast on a plate, two toasts, and one has got jam
  on. And a banana but its a bit brown so I dont want it.
requests:
  - text: the toast with jam on
    targets: [toast-2]
  - text: a piece of toast
    targets: [toast-1, toast-2]
  - text: Daddy's coffee
    targets: [mug-1]
  - text: the banana
    targets: [banana-1]
  - text: your spoon
    targets: [spoon-1]
  - text: pass the milk
    targets: [bottle-1]
objects:
  - id: bowl-1
    category: bowl
    position: [0.00, 0.20, 0.04]
    contents: cereal
  - id: spoon-1
    category: spoon
    position: [0.02, 0.20, 0.06]
    in: bowl-1
  - id: bottle-1
    category: bottle
    position: [0.18, 0.30, 0.10]
    contents: milk
  - id: mug-1
    category: mug
    position: [0.40, 0.45, 0.05]
    contents: coffee
    state: hot
    owner: daddy
  - id: plate-1
    category: plate
    position: [-0.30, 0.30, 0.01]
  - id: toast-1
    category: toast
    position: [-0.33, 0.30, 0.02]
    rests_on: plate-1
  - id: toast-2
    category: toast
    position: [-0.27, 0.30, 0.02]
    rests_on: plate-1
    topping: jam
  - id: banana-1
    category: banana
    position: [-0.10, 0.55, 0.02]
    color: brown
