name: r4b-typos-kitchen
batch: "reading-r4b"
style: "typos"
description: >
  Brekfast stuff is still on the tabel: a bowl of porige (gone cold), two spoons, a
  carton of mlik, a jar of marmelade, three slices of toast piled on a plate with
  the burnt one on top, and the tea pot with it's lid on. Teh sugar bowl is empy.
requests:
  - text: the porridge
    targets: [bowl-1]
  - text: a slice of toast that isn't burnt
    targets: [toast-1, toast-2]
  - text: the burnt toast
    targets: [toast-3]
  - text: the milk
    targets: [carton-1]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: the marmalade
    targets: [jar-1]
  - text: the teapot
    targets: [teapot-1]
objects:
  - {id: bowl-1, category: bowl, contents: porridge, state: cold, position: [-0.25, 0.25, 0.04]}
  - {id: spoon-1, category: spoon, position: [-0.10, 0.15, 0.01]}
  - {id: spoon-2, category: spoon, position: [-0.05, 0.18, 0.01]}
  - {id: carton-1, category: carton, contents: milk, position: [0.30, 0.55, 0.10]}
  - {id: jar-1, category: jar, contents: marmalade, position: [0.10, 0.55, 0.05]}
  - {id: plate-1, category: plate, position: [0.15, 0.25, 0.01]}
  - {id: toast-1, category: toast, rests_on: plate-1, position: [0.15, 0.25, 0.025]}
  - {id: toast-2, category: toast, rests_on: toast-1, position: [0.15, 0.25, 0.035]}
  - {id: toast-3, category: toast, state: burnt, rests_on: toast-2, position: [0.15, 0.25, 0.045]}
  - {id: teapot-1, category: teapot, state: "lid on", position: [-0.20, 0.60, 0.09]}
  - {id: sugar-bowl-1, category: sugar bowl, state: empty, position: [0.45, 0.35, 0.04]}
