name: r5b-child-breakfast
batch: "reading-r5b"
style: "child"
description: >
  At breakfast there is a big bowl of cereal that is mine and a small bowl that
  is my brothers. Mummy has coffee in her special mug with the cat on. There is
  toast on a plate, two toasts, and one has jam and the other one doesnt. The
  milk is there. And the salt and pepper that look like chickens!!
requests:
  - text: the toast with jam on
    targets: [toast-2]
  - text: a piece of toast
    targets: [toast-1, toast-2]
  - text: mummy's mug
    targets: [mug-1]
  - text: the small bowl
    targets: [bowl-2]
  - text: pass the salt
    targets: [shaker-1]
  - text: one of the chickens
    targets: [shaker-1, shaker-2]
objects:
  - {id: bowl-1, category: bowl, position: [-0.20, 0.15, 0.04], size: 2, contents: cereal}
  - {id: bowl-2, category: bowl, position: [0.20, 0.15, 0.03], size: 1}
  - {id: mug-1, category: mug, position: [0.00, 0.40, 0.05], contents: coffee, pattern: cat}
  - {id: plate-1, category: plate, position: [0.00, 0.22, 0.01]}
  - {id: toast-1, category: toast, position: [-0.04, 0.22, 0.02], rests_on: plate-1}
  - {id: toast-2, category: toast, position: [0.04, 0.22, 0.02], rests_on: plate-1, topping: jam}
  - {id: milk-1, category: milk, position: [-0.30, 0.45, 0.10]}
  - {id: shaker-1, category: salt shaker, position: [0.30, 0.45, 0.04], shape: chicken}
  - {id: shaker-2, category: pepper shaker, position: [0.35, 0.45, 0.04], shape: chicken}
